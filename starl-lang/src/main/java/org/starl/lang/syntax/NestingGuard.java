package org.starl.lang.syntax;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.Token;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.Reporter;

/**
 * A look at the tokens, before the parser recurses into them, for nesting beyond the
 * {@link Limits}: a file of a million {@code (} would otherwise take the parser a million
 * levels of recursion to refuse. What it counts never exceeds what {@link AstBuilder} counts
 * for the same place (brackets and pending prefix operators are each one level of an
 * expression; loops, {@code if}s and {@code elseif}s are levels of statements), so it refuses
 * nothing that the builder would accept; the builder checks the rest exactly.
 */
final class NestingGuard {
    /** An open loop or {@code if}: how many levels it adds, and whether an 'end' closes it. */
    private static final class Opener {
        int levels = 1;
        boolean block;

        Opener(boolean block) {
            this.block = block;
        }
    }

    private final Reporter reporter;
    /** The expression depth at each open bracket, and the depth inside it. */
    private final List<int[]> brackets = new ArrayList<>();
    private int depth;
    private int base;
    private final List<Opener> openers = new ArrayList<>();
    private int statementLevels;

    private NestingGuard(Reporter reporter) {
        this.reporter = reporter;
    }

    /** True if {@code tokens} nest within the limits; otherwise reports S08 at the first token beyond them. */
    static boolean withinLimits(List<Token> tokens, Reporter reporter) {
        return new NestingGuard(reporter).scan(tokens);
    }

    private boolean scan(List<Token> tokens) {
        Token previous = null;
        for (int i = 0; i < tokens.size(); i++) {
            Token token = tokens.get(i);
            if (!expression(token, previous) || !statement(token, i + 1 < tokens.size() ? tokens.get(i + 1) : null)) {
                return false;
            }
            previous = token;
        }
        return true;
    }

    private boolean expression(Token token, Token previous) {
        switch (token.getType()) {
            case StarlLexer.LPAREN, StarlLexer.LBRACK -> {
                brackets.add(new int[] {depth, base});
                depth++;
                base = depth;
                return depth <= Limits.MAX_EXPRESSION_DEPTH || tooDeep(token, "expression", Limits.MAX_EXPRESSION_DEPTH);
            }
            case StarlLexer.RPAREN, StarlLexer.RBRACK -> {
                if (brackets.isEmpty()) {
                    depth = base;
                } else {
                    int[] outer = brackets.remove(brackets.size() - 1);
                    depth = outer[0];
                    base = outer[1];
                }
                return true;
            }
            case StarlLexer.MINUS, StarlLexer.BANG, StarlLexer.NOT -> {
                if (previous != null && endsOperand(previous.getType())) {
                    depth = base;
                    return true;
                }
                // A prefix operator holds until its operand ends.
                depth++;
                return depth <= Limits.MAX_EXPRESSION_DEPTH || tooDeep(token, "expression", Limits.MAX_EXPRESSION_DEPTH);
            }
            case StarlLexer.NL, StarlParser.ITEM_SEP, StarlLexer.SEMI -> {
                brackets.clear();
                depth = 0;
                base = 0;
                return true;
            }
            case StarlLexer.ID, StarlLexer.INT_LIT, StarlLexer.FLOAT_LIT, StarlLexer.STRING_LIT, StarlLexer.TRUE,
                 StarlLexer.FALSE, StarlLexer.DOT -> {
                return true;
            }
            default -> {
                // A binary operator, ',' or a keyword: the prefix operators before it have their operand.
                depth = base;
                return true;
            }
        }
    }

    private boolean statement(Token token, Token next) {
        switch (token.getType()) {
            case StarlLexer.FOR, StarlLexer.FOREACH, StarlLexer.WHILE, StarlLexer.IF -> {
                if (statementLevels > Limits.MAX_STATEMENT_DEPTH) {
                    return tooDeep(token, "statement", Limits.MAX_STATEMENT_DEPTH);
                }
                openers.add(new Opener(token.getType() != StarlLexer.IF));
                statementLevels++;
                return true;
            }
            case StarlLexer.THEN -> {
                if (next != null && next.getType() == StarlLexer.NL && !openers.isEmpty()) {
                    last().block = true;
                }
                return true;
            }
            case StarlLexer.ELSEIF -> {
                if (openers.isEmpty() || !last().block) {
                    return true;
                }
                last().levels++;
                statementLevels++;
                return statementLevels - 1 <= Limits.MAX_STATEMENT_DEPTH
                        || tooDeep(token, "'elseif'", Limits.MAX_STATEMENT_DEPTH);
            }
            case StarlLexer.NL -> {
                // One-line 'if's end with their line.
                while (!openers.isEmpty() && !last().block) {
                    statementLevels -= openers.remove(openers.size() - 1).levels;
                }
                return true;
            }
            case StarlLexer.END -> {
                while (!openers.isEmpty()) {
                    Opener closed = openers.remove(openers.size() - 1);
                    statementLevels -= closed.levels;
                    if (closed.block) {
                        break;
                    }
                }
                return true;
            }
            case StarlParser.ITEM_SEP -> {
                openers.clear();
                statementLevels = 0;
                return true;
            }
            default -> {
                return true;
            }
        }
    }

    private Opener last() {
        return openers.get(openers.size() - 1);
    }

    private boolean tooDeep(Token token, String what, int limit) {
        reporter.report(DiagnosticCode.TOO_DEEP, LineTokens.span(token), what, limit);
        return false;
    }

    private static boolean endsOperand(int type) {
        return switch (type) {
            case StarlLexer.ID, StarlLexer.INT_LIT, StarlLexer.FLOAT_LIT, StarlLexer.STRING_LIT, StarlLexer.TRUE,
                 StarlLexer.FALSE, StarlLexer.RPAREN, StarlLexer.RBRACK -> true;
            default -> false;
        };
    }
}
