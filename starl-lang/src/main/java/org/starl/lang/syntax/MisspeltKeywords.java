package org.starl.lang.syntax;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.TokenStream;
import org.antlr.v4.runtime.misc.IntervalSet;
import org.starl.lang.diag.NearestName;

/**
 * Where a syntax error comes from a keyword written wrong: a name the parser read where a
 * keyword belonged ({@code thn}, {@code ef}), a name that starts a statement or an item and
 * is followed by what follows a keyword ({@code whle x < 3}, {@code fnu f(a: Int)}), a lone
 * name that was to be an {@code end} ({@code endd}), and the other languages' spellings of
 * {@code elseif} ({@code elif}, {@code elsif}; {@code else if} in a block {@code if}).
 * The nearest keyword is found as names are ({@link NearestName}).
 */
final class MisspeltKeywords {
    /**
     * What was found: where, what was written, and the keyword meant, or for another
     * language's {@code elseif} ({@code elseIf}) how StarL writes the branch there.
     */
    record Finding(Token at, String written, String keyword, boolean elseIf) {
    }

    /** How a further branch of a block {@code if} is written. */
    static final String BLOCK_ELSE_IF = "elseif condition then";
    /** How a further branch of a one-line {@code if} is written. */
    static final String INLINE_ELSE_IF = "else if condition then";

    /** Keywords the parser may expect where it found a name instead. */
    private static final Map<Integer, String> EXPECTABLE = new LinkedHashMap<>();
    /** Keywords that start a statement, and what follows them on its line. */
    private static final List<String> STATEMENT_STARTS = List.of("if", "for", "foreach", "while", "return", "elseif",
            "else");
    /** Keywords that start a top-level item. */
    private static final List<String> ITEM_STARTS = List.of("fun", "sharedsw", "sharedmw", "atomic");
    /** Other languages' words for {@code fun}, which no edit distance finds. */
    private static final Set<String> FUN_ALIASES = Set.of("function", "func", "def", "fn");
    /** Other languages' words for {@code elseif}. */
    private static final Set<String> ELSE_IF_ALIASES = Set.of("elif", "elsif", "elsf");
    /** Other languages' words for {@code end}. */
    private static final Set<String> END_ALIASES = Set.of("endif", "endwhile", "endfor", "endforeach", "fi", "od");

    static {
        EXPECTABLE.put(StarlLexer.PRE, "pre");
        EXPECTABLE.put(StarlLexer.EFF, "eff");
        EXPECTABLE.put(StarlLexer.THEN, "then");
        EXPECTABLE.put(StarlLexer.ELSE, "else");
        EXPECTABLE.put(StarlLexer.ELSEIF, "elseif");
        EXPECTABLE.put(StarlLexer.END, "end");
        EXPECTABLE.put(StarlLexer.TO, "to");
        EXPECTABLE.put(StarlLexer.IN, "in");
    }

    private MisspeltKeywords() {
    }

    /**
     * The misspelt keyword behind a syntax error found at {@code found} where {@code expected}
     * would fit, in an item that starts with {@code itemStart}; null if none is likely.
     */
    static Finding at(TokenStream tokens, Token found, IntervalSet expected, Token itemStart) {
        if (found.getType() == StarlLexer.IF && previous(tokens, found).getType() == StarlLexer.ELSE
                && expected.contains(StarlLexer.NL)) {
            // 'else if' where a block if's 'else' ends its line.
            return new Finding(previous(tokens, found), "else if", BLOCK_ELSE_IF, true);
        }
        if (found.getType() == StarlLexer.ID) {
            String written = found.getText();
            if (ELSE_IF_ALIASES.contains(written) && (expected.contains(StarlLexer.ELSE) || afterInlineThen(tokens, found))) {
                return new Finding(found, written, INLINE_ELSE_IF, true);
            }
            List<String> keywords = new ArrayList<>();
            EXPECTABLE.forEach((type, keyword) -> {
                if (expected.contains(type)) {
                    keywords.add(keyword);
                }
            });
            if (!keywords.contains("else") && afterInlineThen(tokens, found)) {
                // A one-line if may be complete before its 'else': the parser expects no more.
                keywords.add("else");
            }
            String keyword = NearestName.among(written, keywords);
            if (keyword != null) {
                return new Finding(found, written, keyword, false);
            }
        }
        if (itemStart != null && itemStart.getType() == StarlLexer.ID && itemStart.getCharPositionInLine() == 0
                && found.getTokenIndex() == itemStart.getTokenIndex() + 1 && found.getType() == StarlLexer.ID) {
            // 'fnu f(...)', 'sharedmv n: Int': two names where an item starts with a keyword and a name.
            String written = itemStart.getText();
            String keyword = FUN_ALIASES.contains(written) ? "fun" : NearestName.among(written, ITEM_STARTS);
            if (keyword != null) {
                return new Finding(itemStart, written, keyword, false);
            }
        }
        Token start = statementStart(tokens, found);
        if (start != null && start.getType() == StarlLexer.ID && found.getTokenIndex() == start.getTokenIndex() + 1
                && startsOperand(found.getType())) {
            // 'whle x < 3', 'retrun 1', 'elif x > 0 then': a name, then what follows a keyword.
            String written = start.getText();
            if (ELSE_IF_ALIASES.contains(written)) {
                return new Finding(start, written, BLOCK_ELSE_IF, true);
            }
            String keyword = NearestName.among(written, STATEMENT_STARTS);
            if (keyword != null) {
                return new Finding(start, written, keyword, false);
            }
        }
        return null;
    }

    /**
     * A statement of one name, between the tokens {@code from} and {@code to}, that was meant
     * to be the {@code end} a construct lacks ({@code endd}, {@code endif}); null if none.
     */
    static Finding lostEnd(TokenStream tokens, int from, int to) {
        for (int i = Math.max(1, from); i < to && i + 1 < tokens.size(); i++) {
            Token token = tokens.get(i);
            if (token.getType() != StarlLexer.ID || tokens.get(i - 1).getType() != StarlLexer.NL) {
                continue;
            }
            int next = tokens.get(i + 1).getType();
            if (next != StarlLexer.NL && next != StarlParser.ITEM_SEP && next != Token.EOF) {
                continue;
            }
            String written = token.getText();
            if (END_ALIASES.contains(written) || "end".equals(NearestName.among(written, List.of("end")))) {
                return new Finding(token, written, "end", false);
            }
        }
        return null;
    }

    /** The first token of the statement {@code found} is in: the one after the last line break, ';', 'eff', 'then' or 'else' before it. */
    private static Token statementStart(TokenStream tokens, Token found) {
        for (int i = found.getTokenIndex() - 1; i >= 0; i--) {
            int type = tokens.get(i).getType();
            if (type == StarlLexer.NL || type == StarlParser.ITEM_SEP || type == StarlLexer.SEMI
                    || type == StarlLexer.EFF || type == StarlLexer.THEN || type == StarlLexer.ELSE) {
                return tokens.get(i + 1);
            }
        }
        return found.getTokenIndex() > 0 ? tokens.get(0) : null;
    }

    /** True if {@code found} follows the 'then' of a one-line if on its line, with no 'else' between. */
    private static boolean afterInlineThen(TokenStream tokens, Token found) {
        for (int i = found.getTokenIndex() - 1; i >= 0; i--) {
            Token token = tokens.get(i);
            if (token.getLine() != found.getLine() || token.getType() == StarlLexer.ELSE
                    || token.getType() == StarlLexer.NL || token.getType() == StarlParser.ITEM_SEP) {
                return false;
            }
            if (token.getType() == StarlLexer.THEN) {
                return true;
            }
        }
        return false;
    }

    private static Token previous(TokenStream tokens, Token token) {
        return tokens.get(Math.max(0, token.getTokenIndex() - 1));
    }

    /** True for a token that can begin what follows a statement keyword: an expression or a loop variable. */
    private static boolean startsOperand(int type) {
        return switch (type) {
            case StarlLexer.ID, StarlLexer.INT_LIT, StarlLexer.FLOAT_LIT, StarlLexer.STRING_LIT, StarlLexer.TRUE,
                 StarlLexer.FALSE, StarlLexer.LPAREN, StarlLexer.MINUS, StarlLexer.BANG, StarlLexer.NOT -> true;
            default -> false;
        };
    }
}
