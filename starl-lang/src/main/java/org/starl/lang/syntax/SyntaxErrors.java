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
import org.starl.lang.diag.Span;

/**
 * ANTLR's recovery with StarL's messages: instead of a token dump, each syntax error says
 * what was expected in words a programmer knows, from where the parser was (the guard of a
 * block, the body of a function, ...), and names a keyword written wrong as such
 * ({@link MisspeltKeywords}). At most one syntax error is reported per top-level item, since
 * the ones after the first in an item are usually echoes of it; each item is read afresh.
 * It is one concept, ANTLR's error strategy for StarL, and is kept whole.
 */
final class SyntaxErrors extends DefaultErrorStrategy {
    private static final IntervalSet CONTINUATIONS = new IntervalSet(
            StarlLexer.AND, StarlLexer.OR, StarlLexer.ANDAND, StarlLexer.OROR, StarlLexer.EQ, StarlLexer.NE,
            StarlLexer.LE, StarlLexer.GE, StarlLexer.LT, StarlLexer.GT, StarlLexer.PLUS_ASSIGN, StarlLexer.MINUS_ASSIGN,
            StarlLexer.STAR_ASSIGN, StarlLexer.SLASH_ASSIGN, StarlLexer.INC, StarlLexer.DEC, StarlLexer.PLUS,
            StarlLexer.MINUS, StarlLexer.STAR, StarlLexer.SLASH, StarlLexer.PERCENT, StarlLexer.ASSIGN,
            StarlLexer.LBRACK, StarlLexer.DOT);
    private final Reporter reporter;
    private final TokenStream anchorStream;
    /** Errors at tokens up to this index are not reported: they lie in the item of the last one reported. */
    private int quietThrough = -1;

    SyntaxErrors(Reporter reporter, TokenStream tokens) {
        this.reporter = reporter;
        this.anchorStream = tokens;
    }

    /**
     * ANTLR's recovery, with the item as the unit: inside an item it never consumes the
     * separator that ends the item (a construct that lacks its 'end' would otherwise swallow
     * the next item as its statements), and where an item cannot even be started, the rest of
     * it is skipped. Either way the next item is parsed afresh.
     */
    @Override
    public void recover(Parser parser, RecognitionException e) {
        TokenStream tokens = parser.getInputStream();
        ParserRuleContext context = parser.getContext();
        if (context instanceof StarlParser.ItemContext || context instanceof StarlParser.ProgramContext) {
            // An item that cannot be read: skip the rest of it, its separator too, and read the
            // next one afresh (ANTLR would take each name in it for the start of an item).
            while (tokens.LA(1) != Token.EOF && tokens.LA(1) != StarlParser.ITEM_SEP) {
                parser.consume();
            }
            if (tokens.LA(1) == StarlParser.ITEM_SEP) {
                parser.consume();
            }
            endErrorCondition(parser);
            return;
        }
        if ((tokens.LA(1) == StarlParser.ITEM_SEP || tokens.LA(1) == Token.EOF) && itemStart(context) != null) {
            return;
        }
        super.recover(parser, e);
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
        if (found.getTokenIndex() <= quietThrough) {
            return;
        }
        TokenStream tokens = parser.getInputStream();
        ParserRuleContext context = parser.getContext();
        String foundText = foundText(tokens, found);
        Token itemStart = itemStart(context);

        MisspeltKeywords.Finding misspelt = MisspeltKeywords.at(tokens, found, expected, itemStart);
        if (misspelt != null) {
            reportKeyword(tokens, misspelt, found);
            return;
        }
        // An item that starts at column 1 but reads like a statement: an unindented line.
        if (unindented(tokens, found, context)) {
            report(found, DiagnosticCode.UNINDENTED_LINE, LineTokens.span(context.getStart()));
            return;
        }
        if (context instanceof StarlParser.BlockDeclContext block && block.name != null) {
            if (expected.contains(StarlLexer.PRE)) {
                report(found, DiagnosticCode.MISSING_PRE, LineTokens.span(found),
                        LineTokens.shortened(block.name.getText()), foundText);
                return;
            }
            if (expected.contains(StarlLexer.EFF)) {
                report(found, DiagnosticCode.MISSING_EFF, LineTokens.span(found),
                        LineTokens.shortened(block.name.getText()), foundText);
                return;
            }
        }
        if (expected.contains(StarlLexer.THEN)) {
            String keyword = context instanceof StarlParser.ElseIfPartContext ? "elseif" : "if";
            report(found, DiagnosticCode.MISSING_THEN, LineTokens.span(found), keyword, foundText);
            return;
        }
        if ((expected.contains(StarlLexer.END) || expected.contains(StarlLexer.NL)) && endsItem(found)) {
            ParserRuleContext opener = opener(context);
            if (opener != null) {
                // The construct's 'end' may be there, misspelt, as a statement of its own.
                MisspeltKeywords.Finding lost = MisspeltKeywords.lostEnd(tokens, opener.getStart().getTokenIndex(),
                        found.getTokenIndex());
                if (lost != null) {
                    reportKeyword(tokens, lost, found);
                    return;
                }
                report(found, DiagnosticCode.MISSING_END, LineTokens.span(pointAt(tokens, found)),
                        construct(opener), opener.getStart().getLine(), endFoundText(tokens, found));
                return;
            }
        }
        if (context instanceof StarlParser.ItemContext || context instanceof StarlParser.ProgramContext) {
            Token before = found.getTokenIndex() > 0 ? token(tokens, found.getTokenIndex() - 1) : null;
            if (before != null && before.getType() != StarlParser.ITEM_SEP && before.getType() != StarlLexer.NL
                    && found.getType() != StarlLexer.NL && found.getType() != StarlParser.ITEM_SEP
                    && found.getType() != Token.EOF && before.getLine() == found.getLine()) {
                report(found, DiagnosticCode.EXPECTED, LineTokens.span(found), "the end of the statement", foundText);
                return;
            }
            // After a complete item, a line break means the next line is what does not fit.
            Token next = pointAt(tokens, found);
            report(next, DiagnosticCode.BAD_ITEM_START, LineTokens.span(next), foundText(tokens, next));
            return;
        }
        report(found, DiagnosticCode.EXPECTED, LineTokens.span(found), expectedText(expected),
                foundText + hint(tokens, found, expected));
    }

    /**
     * Reports one syntax error and silences the rest of its item: after an error the parser
     * cannot know what the item's other lines mean (which construct an 'end' closes, where a
     * statement ends), so what it would say of them is mostly an echo of the first error. The
     * next item, which starts at column 1 whatever came before, is read afresh.
     *
     * @param anchor the token in whose item the error lies
     */
    private void report(Token anchor, DiagnosticCode code, Span span, Object... args) {
        reporter.report(code, span, args);
        quietThrough = itemEnd(anchorStream, anchor.getTokenIndex());
    }

    private void reportKeyword(TokenStream tokens, MisspeltKeywords.Finding finding, Token found) {
        Token at = finding.at();
        Span span = LineTokens.span(at);
        if (finding.elseIf()) {
            // 'else if' is two tokens: point at both.
            Token last = "else if".equals(finding.written()) ? token(tokens, at.getTokenIndex() + 1) : at;
            span = new Span(span.line(), span.column(), last.getStopIndex() - at.getStartIndex() + 1);
            report(found, DiagnosticCode.FOREIGN_ELSE_IF, span, finding.written(), finding.keyword());
        } else {
            report(found, DiagnosticCode.MISSPELT_KEYWORD, span, LineTokens.shortened(finding.written()),
                    finding.keyword());
        }
    }

    /** The index of the separator that ends the item holding the token at {@code index} (or of the end of the file). */
    private static int itemEnd(TokenStream tokens, int index) {
        int i = Math.max(0, index);
        while (i < tokens.size() - 1 && tokens.get(i).getType() != StarlParser.ITEM_SEP) {
            i++;
        }
        return i;
    }

    /** The first token of the item being parsed, or null outside one. */
    private static Token itemStart(ParserRuleContext context) {
        for (ParserRuleContext c = context; c != null; c = c.getParent()) {
            if (c instanceof StarlParser.ItemContext) {
                return c.getStart();
            }
        }
        return null;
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
