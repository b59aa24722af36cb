package org.starl.lang.syntax;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.CommonToken;
import org.antlr.v4.runtime.Token;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * Lexes a source and decides its line structure, so that the grammar stays context-free:
 * <ul>
 *   <li>a newline after a token that cannot end a statement (a binary operator, '=', ',',
 *       '(', '[', 'pre', 'to', 'in') is dropped, so the statement continues on the next line;</li>
 *   <li>blank lines, comment-only lines and leading newlines are dropped;</li>
 *   <li>a newline whose next line starts at column 1 with a name or 'fun', 'sharedsw',
 *       'sharedmw', 'atomic' ends a top-level item and becomes {@code ITEM_SEP}; the others
 *       end a statement and stay {@code NL};</li>
 *   <li>the text ends with an {@code ITEM_SEP};</li>
 *   <li>stray characters and unclosed strings and comments are reported and repaired.</li>
 * </ul>
 */
final class LineTokens {
    private LineTokens() {
    }

    /** The parser's tokens for the source of {@code reporter}, lexical errors reported. */
    static List<Token> of(Reporter reporter) {
        StarlLexer lexer = new StarlLexer(CharStreams.fromString(reporter.source().text(), reporter.source().name()));
        lexer.removeErrorListeners();
        List<Token> raw = new ArrayList<>();
        for (Token token = lexer.nextToken(); token.getType() != Token.EOF; token = lexer.nextToken()) {
            Token kept = repaired(token, reporter);
            if (kept != null) {
                raw.add(kept);
            }
        }
        Token eof = lexer.nextToken();
        return structured(raw, eof);
    }

    /** The token as the parser should see it, or null to drop it; reports what is wrong with it. */
    private static Token repaired(Token token, Reporter reporter) {
        switch (token.getType()) {
            case StarlLexer.BAD_CHAR -> {
                reporter.report(DiagnosticCode.UNEXPECTED_CHARACTER, span(token), printable(token.getText()));
                return null;
            }
            case StarlLexer.UNTERMINATED_STRING -> {
                reporter.report(DiagnosticCode.UNTERMINATED_STRING, span(token));
                CommonToken string = new CommonToken(token);
                string.setType(StarlLexer.STRING_LIT);
                string.setText(token.getText() + "\"");
                return string;
            }
            case StarlLexer.ID -> {
                int length = token.getText().length();
                if (length > Limits.MAX_NAME_LENGTH) {
                    reporter.report(DiagnosticCode.NAME_TOO_LONG, span(token), length, Limits.MAX_NAME_LENGTH);
                }
                return token;
            }
            case StarlLexer.BLOCK_COMMENT -> {
                String text = token.getText();
                if (text.length() < 4 || !text.endsWith("*/")) {
                    reporter.report(DiagnosticCode.UNTERMINATED_COMMENT, span(token));
                }
                return null;
            }
            default -> {
                return token;
            }
        }
    }

    /** Token text as a message quotes it: a long one cut in the middle ({@code 1000000000...00000e5}). */
    static String shortened(String text) {
        return text.length() <= 40 ? text : text.substring(0, 24) + "..." + text.substring(text.length() - 8);
    }

    private static String printable(String text) {
        char c = text.charAt(0);
        return c < ' ' || c == 127 ? String.format("\\u%04x", (int) c) : text;
    }

    private static List<Token> structured(List<Token> raw, Token eof) {
        List<Token> out = new ArrayList<>(raw.size() + 2);
        Token previous = null;
        for (int i = 0; i < raw.size(); i++) {
            Token token = raw.get(i);
            if (token.getType() != StarlLexer.NL) {
                out.add(token);
                previous = token;
                continue;
            }
            if (previous == null || previous.getType() == StarlLexer.NL || previous.getType() == StarlParser.ITEM_SEP
                    || continues(previous.getType())) {
                continue;
            }
            Token next = nextSignificant(raw, i + 1);
            CommonToken separator = new CommonToken(token);
            separator.setText("\n");
            if (next == null || startsItem(next)) {
                separator.setType(StarlParser.ITEM_SEP);
            }
            out.add(separator);
            previous = separator;
        }
        if (previous != null && previous.getType() != StarlParser.ITEM_SEP) {
            // A copy of the EOF token keeps its source: ANTLR's recovery reads it from the token it conjures after.
            CommonToken end = new CommonToken(eof);
            end.setType(StarlParser.ITEM_SEP);
            end.setText("\n");
            end.setLine(previous.getLine());
            end.setCharPositionInLine(previous.getCharPositionInLine() + Math.max(1, length(previous)));
            end.setStartIndex(eof.getStartIndex());
            end.setStopIndex(eof.getStartIndex() - 1);
            if (previous.getType() == StarlLexer.NL) {
                out.set(out.size() - 1, end);
            } else {
                out.add(end);
            }
        }
        out.add(eof);
        for (int i = 0; i < out.size(); i++) {
            if (out.get(i) instanceof CommonToken common) {
                common.setTokenIndex(i);
            }
        }
        return out;
    }

    private static int length(Token token) {
        return token.getText() == null ? 1 : token.getText().length();
    }

    private static Token nextSignificant(List<Token> raw, int from) {
        for (int i = from; i < raw.size(); i++) {
            if (raw.get(i).getType() != StarlLexer.NL) {
                return raw.get(i);
            }
        }
        return null;
    }

    private static boolean startsItem(Token token) {
        if (token.getCharPositionInLine() != 0) {
            return false;
        }
        int type = token.getType();
        return type == StarlLexer.ID || type == StarlLexer.FUN || type == StarlLexer.SHAREDSW
                || type == StarlLexer.SHAREDMW || type == StarlLexer.ATOMIC;
    }

    /** True for a token after which a line cannot end a statement. */
    static boolean continues(int type) {
        return switch (type) {
            case StarlLexer.PLUS, StarlLexer.MINUS, StarlLexer.STAR, StarlLexer.SLASH, StarlLexer.PERCENT,
                 StarlLexer.EQ, StarlLexer.NE, StarlLexer.LT, StarlLexer.LE, StarlLexer.GT, StarlLexer.GE,
                 StarlLexer.ANDAND, StarlLexer.OROR, StarlLexer.AND, StarlLexer.OR, StarlLexer.BANG, StarlLexer.NOT,
                 StarlLexer.ASSIGN, StarlLexer.PLUS_ASSIGN, StarlLexer.MINUS_ASSIGN, StarlLexer.STAR_ASSIGN,
                 StarlLexer.SLASH_ASSIGN, StarlLexer.COMMA, StarlLexer.LPAREN, StarlLexer.LBRACK,
                 StarlLexer.PRE, StarlLexer.TO, StarlLexer.IN -> true;
            default -> false;
        };
    }

    /** The span of a token. */
    static Span span(Token token) {
        int length = token.getStopIndex() - token.getStartIndex() + 1;
        if (token.getType() == StarlLexer.BLOCK_COMMENT || length < 1) {
            String text = token.getText();
            length = text == null ? 1 : text.indexOf('\n') >= 0 ? text.indexOf('\n') : text.length();
        }
        return new Span(Math.max(1, token.getLine()), token.getCharPositionInLine() + 1, length);
    }
}
