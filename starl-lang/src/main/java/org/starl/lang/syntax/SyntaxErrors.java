package org.starl.lang.syntax;

import org.antlr.v4.runtime.DefaultErrorStrategy;
import org.antlr.v4.runtime.FailedPredicateException;
import org.antlr.v4.runtime.InputMismatchException;
import org.antlr.v4.runtime.NoViableAltException;
import org.antlr.v4.runtime.Parser;
import org.antlr.v4.runtime.ParserRuleContext;
import org.antlr.v4.runtime.RecognitionException;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.TokenStream;
import org.antlr.v4.runtime.misc.IntervalSet;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.Reporter;

/**
 * ANTLR's recovery with StarL's messages: instead of a token dump, each syntax error says
 * what was expected in words a programmer knows, from where the parser was (the guard of a
 * block, the body of a function, ...). At most one syntax error is reported per line, since
 * the ones after the first on a line are usually echoes of it.
 */
final class SyntaxErrors extends DefaultErrorStrategy {
    private static final IntervalSet CONTINUATIONS = new IntervalSet(
            StarlLexer.AND, StarlLexer.OR, StarlLexer.ANDAND, StarlLexer.OROR, StarlLexer.EQ, StarlLexer.NE,
            StarlLexer.LE, StarlLexer.GE, StarlLexer.LT, StarlLexer.GT, StarlLexer.PLUS_ASSIGN, StarlLexer.MINUS_ASSIGN,
            StarlLexer.STAR_ASSIGN, StarlLexer.SLASH_ASSIGN, StarlLexer.INC, StarlLexer.DEC, StarlLexer.PLUS,
            StarlLexer.MINUS, StarlLexer.STAR, StarlLexer.SLASH, StarlLexer.PERCENT, StarlLexer.ASSIGN,
            StarlLexer.LBRACK, StarlLexer.DOT);
    private final Reporter reporter;
    private int lastLine = -1;

    SyntaxErrors(Reporter reporter) {
        this.reporter = reporter;
    }

    @Override
    public void reportError(Parser parser, RecognitionException e) {
        if (inErrorRecoveryMode(parser)) {
            return;
        }
        beginErrorCondition(parser);
        Token found = e instanceof NoViableAltException noViable ? noViable.getOffendingToken() : e.getOffendingToken();
        if (found == null) {
            found = parser.getCurrentToken();
        }
        IntervalSet expected = e instanceof FailedPredicateException ? parser.getExpectedTokens() : expectedOf(parser, e);
        describe(parser, found, expected);
    }

    private static IntervalSet expectedOf(Parser parser, RecognitionException e) {
        if (e instanceof InputMismatchException || e.getExpectedTokens() == null) {
            return parser.getExpectedTokens();
        }
        return e.getExpectedTokens();
    }

    @Override
    protected void reportUnwantedToken(Parser parser) {
        if (inErrorRecoveryMode(parser)) {
            return;
        }
        beginErrorCondition(parser);
        describe(parser, parser.getCurrentToken(), getExpectedTokens(parser));
    }

    @Override
    protected void reportMissingToken(Parser parser) {
        if (inErrorRecoveryMode(parser)) {
            return;
        }
        beginErrorCondition(parser);
        describe(parser, parser.getCurrentToken(), getExpectedTokens(parser));
    }

    private void describe(Parser parser, Token found, IntervalSet expected) {
        int line = found.getType() == Token.EOF ? -2 : found.getLine();
        if (line == lastLine) {
            return;
        }
        lastLine = line;
        ParserRuleContext context = parser.getContext();
        String foundText = foundText(parser.getInputStream(), found);

        // An item that starts at column 1 but reads like a statement: an unindented line.
        if (unindented(parser.getInputStream(), found, context)) {
            Token start = context.getStart();
            lastLine = start.getLine();
            reporter.report(DiagnosticCode.UNINDENTED_LINE, LineTokens.span(start));
            return;
        }
        if (context instanceof StarlParser.BlockDeclContext block && block.name != null) {
            if (expected.contains(StarlLexer.PRE)) {
                reporter.report(DiagnosticCode.MISSING_PRE, LineTokens.span(found),
                        LineTokens.shortened(block.name.getText()), foundText);
                return;
            }
            if (expected.contains(StarlLexer.EFF)) {
                reporter.report(DiagnosticCode.MISSING_EFF, LineTokens.span(found),
                        LineTokens.shortened(block.name.getText()), foundText);
                return;
            }
        }
        if (expected.contains(StarlLexer.THEN)) {
            String keyword = context instanceof StarlParser.ElseIfPartContext ? "elseif" : "if";
            reporter.report(DiagnosticCode.MISSING_THEN, LineTokens.span(found), keyword, foundText);
            return;
        }
        if ((expected.contains(StarlLexer.END) || expected.contains(StarlLexer.NL)) && endsItem(found)) {
            ParserRuleContext opener = opener(context);
            if (opener != null) {
                reporter.report(DiagnosticCode.MISSING_END, LineTokens.span(pointAt(parser.getInputStream(), found)),
                        construct(opener), opener.getStart().getLine(), endFoundText(parser.getInputStream(), found));
                return;
            }
        }
        if (context instanceof StarlParser.ItemContext || context instanceof StarlParser.ProgramContext) {
            TokenStream tokens = parser.getInputStream();
            Token before = found.getTokenIndex() > 0 ? token(tokens, found.getTokenIndex() - 1) : null;
            if (before != null && before.getType() != StarlParser.ITEM_SEP && before.getType() != StarlLexer.NL
                    && found.getType() != StarlLexer.NL && found.getType() != StarlParser.ITEM_SEP
                    && found.getType() != Token.EOF && before.getLine() == found.getLine()) {
                reporter.report(DiagnosticCode.EXPECTED, LineTokens.span(found), "the end of the statement", foundText);
                return;
            }
            // After a complete item, a line break means the next line is what does not fit.
            Token next = pointAt(tokens, found);
            lastLine = next.getType() == Token.EOF ? -2 : next.getLine();
            reporter.report(DiagnosticCode.BAD_ITEM_START, LineTokens.span(next), foundText(parser.getInputStream(), next));
            return;
        }
        reporter.report(DiagnosticCode.EXPECTED, LineTokens.span(found), expectedText(expected), foundText + hint(parser.getInputStream(), found, expected));
    }

    /** A hint for the usual reasons of finding {@code found} where it does not fit. */
    private static String hint(TokenStream tokens, Token found, IntervalSet expected) {
        return switch (found.getType()) {
            case StarlLexer.ASSIGN -> !expected.contains(StarlLexer.ASSIGN) && endsOperand(token(tokens, found.getTokenIndex() - 1))
                    ? " (to compare, write '==')" : "";
            case StarlLexer.ELSE -> " (the 'else' of a one-line 'if' stands on the line of its 'if')";
            default -> "";
        };
    }

    /** The token a diagnostic about {@code found} points at: for a line break, the first token of the next line. */
    private static Token pointAt(TokenStream tokens, Token found) {
        if (found.getType() == StarlLexer.NL || found.getType() == StarlParser.ITEM_SEP) {
            Token next = token(tokens, found.getTokenIndex() + 1);
            if (next.getType() != Token.EOF) {
                return next;
            }
        }
        return found;
    }

    /** The token at {@code index}, clamped to the stream (a token conjured by recovery has index -1). */
    private static Token token(TokenStream tokens, int index) {
        return tokens.get(Math.max(0, Math.min(index, tokens.size() - 1)));
    }

    private static boolean endsItem(Token token) {
        return token.getType() == StarlParser.ITEM_SEP || token.getType() == Token.EOF;
    }

    /** True if the item being parsed starts at column 1 with a name and goes on like a statement. */
    private static boolean unindented(TokenStream tokens, Token found, ParserRuleContext context) {
        ParserRuleContext item = context;
        while (item != null && !(item instanceof StarlParser.ItemContext)) {
            item = item.getParent();
        }
        if (item == null) {
            return false;
        }
        Token start = item.getStart();
        if (start.getType() != StarlLexer.ID || start.getCharPositionInLine() != 0) {
            return false;
        }
        int second = start.getTokenIndex() + 1;
        if (found.getTokenIndex() == second) {
            int type = found.getType();
            return type != StarlLexer.COLON && type != StarlLexer.LPAREN;
        }
        // 'name(args' at column 1: a call statement, not a block header 'name()'.
        return found.getTokenIndex() == second + 1 && token(tokens, second).getType() == StarlLexer.LPAREN
                && startsExpression(found.getType());
    }

    private static boolean endsOperand(Token token) {
        return switch (token.getType()) {
            case StarlLexer.ID, StarlLexer.INT_LIT, StarlLexer.FLOAT_LIT, StarlLexer.STRING_LIT, StarlLexer.TRUE,
                 StarlLexer.FALSE, StarlLexer.RPAREN, StarlLexer.RBRACK -> true;
            default -> false;
        };
    }

    private static boolean startsExpression(int type) {
        return switch (type) {
            case StarlLexer.ID, StarlLexer.INT_LIT, StarlLexer.FLOAT_LIT, StarlLexer.STRING_LIT, StarlLexer.TRUE,
                 StarlLexer.FALSE, StarlLexer.LPAREN, StarlLexer.MINUS, StarlLexer.BANG, StarlLexer.NOT -> true;
            default -> false;
        };
    }

    /** The construct an 'end' would close: the innermost function, loop or block-form if. */
    private static ParserRuleContext opener(ParserRuleContext context) {
        for (ParserRuleContext c = context; c != null; c = c.getParent()) {
            if (c instanceof StarlParser.FunDeclContext || c instanceof StarlParser.IfStmtContext) {
                return c;
            }
            if (c instanceof StarlParser.StmtContext stmt && (stmt.FOR() != null || stmt.FOREACH() != null
                    || stmt.WHILE() != null)) {
                return c;
            }
        }
        return null;
    }

    private static String construct(ParserRuleContext opener) {
        if (opener instanceof StarlParser.FunDeclContext fun) {
            return "function '" + (fun.name == null ? "?" : LineTokens.shortened(fun.name.getText())) + "'";
        }
        if (opener instanceof StarlParser.IfStmtContext) {
            return "'if'";
        }
        StarlParser.StmtContext stmt = (StarlParser.StmtContext) opener;
        return stmt.FOR() != null ? "'for' loop" : stmt.FOREACH() != null ? "'foreach' loop" : "'while' loop";
    }

    private static String endFoundText(TokenStream tokens, Token found) {
        if (found.getType() == StarlParser.ITEM_SEP) {
            Token next = token(tokens, found.getTokenIndex() + 1);
            if (next.getType() != Token.EOF) {
                return "the next top-level item on line " + next.getLine();
            }
        }
        return "the end of the file";
    }

    /** What was found, in words: {@code 'eff'}, {@code the end of the line}, {@code the number 42}. */
    static String foundText(TokenStream tokens, Token found) {
        return switch (found.getType()) {
            case Token.EOF -> "the end of the file";
            case StarlLexer.NL -> "the end of the line";
            case StarlParser.ITEM_SEP -> token(tokens, found.getTokenIndex() + 1).getType() == Token.EOF
                    ? "the end of the file" : "the end of the line";
            case StarlLexer.INT_LIT, StarlLexer.FLOAT_LIT -> "the number " + LineTokens.shortened(found.getText());
            case StarlLexer.STRING_LIT -> "a string";
            default -> "'" + LineTokens.shortened(found.getText()) + "'";
        };
    }

    /** What was expected, in words. */
    static String expectedText(IntervalSet all) {
        // Operators that could continue an expression are rarely what is missing; name the rest.
        IntervalSet expected = all.subtract(CONTINUATIONS);
        if (expected.isNil()) {
            expected = all;
        }
        boolean statement = expected.contains(StarlLexer.IF) && expected.contains(StarlLexer.RETURN);
        boolean expression = expected.contains(StarlLexer.INT_LIT) && expected.contains(StarlLexer.LPAREN);
        if (statement) {
            return expected.contains(StarlLexer.END) ? "a statement or 'end'" : "a statement";
        }
        if (expression) {
            return "an expression";
        }
        if (expected.contains(StarlLexer.NL) || expected.contains(StarlParser.ITEM_SEP)) {
            return expected.contains(StarlLexer.SEMI) || !expected.contains(StarlParser.ITEM_SEP)
                    ? "the end of the statement" : "the end of the line";
        }
        if (expected.contains(StarlLexer.ENUM)) {
            return "a type";
        }
        if (expected.size() == 1 && expected.contains(StarlLexer.ID)) {
            return "a name";
        }
        StringBuilder text = new StringBuilder();
        int shown = 0;
        for (int type : expected.toArray()) {
            String name = tokenName(type);
            if (name == null || shown == 4) {
                continue;
            }
            if (shown > 0) {
                text.append(" or ");
            }
            text.append(name);
            shown++;
        }
        return shown == 0 ? "something else" : text.toString();
    }

    private static String tokenName(int type) {
        if (type == StarlLexer.ID) {
            return "a name";
        }
        if (type == StarlLexer.INT_LIT || type == StarlLexer.FLOAT_LIT || type == StarlLexer.STRING_LIT) {
            return null;
        }
        if (type == Token.EOF) {
            return "the end of the file";
        }
        String literal = StarlLexer.VOCABULARY.getLiteralName(type);
        return literal == null ? null : literal;
    }
}
