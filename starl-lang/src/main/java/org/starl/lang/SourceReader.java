package org.starl.lang;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.diag.Span;
import org.starl.lang.syntax.Limits;

/**
 * Reads a {@code .starl} file as UTF-8 text: refuses a file larger than
 * {@link Limits#MAX_SOURCE_BYTES} before reading it, and one that is not UTF-8 with the line,
 * column and byte offset of its first malformed byte sequence.
 */
final class SourceReader {
    private static final char BYTE_ORDER_MARK = '\uFEFF';

    private SourceReader() {
    }

    static SourceFile read(Path path) throws IOException {
        String name = path.toString();
        if (Files.isRegularFile(path) && Files.size(path) > Limits.MAX_SOURCE_BYTES) {
            throw tooLarge(name, Long.toString(Files.size(path)));
        }
        byte[] bytes;
        try (InputStream in = Files.newInputStream(path)) {
            // Bounded whatever the file is: it may grow after the size was read, or be a pipe.
            bytes = in.readNBytes(Limits.MAX_SOURCE_BYTES + 1);
        }
        if (bytes.length > Limits.MAX_SOURCE_BYTES) {
            throw tooLarge(name, "at least " + bytes.length);
        }
        return decode(name, bytes);
    }

    /** The text of {@code bytes}, or the diagnostic at their first malformed UTF-8 sequence. */
    static SourceFile decode(String name, byte[] bytes) throws RejectedSourceException {
        CharsetDecoder decoder = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        // UTF-8 never decodes to more UTF-16 characters than it has bytes.
        CharBuffer out = CharBuffer.allocate(bytes.length);
        CoderResult result = decoder.decode(in, out, true);
        if (!result.isError()) {
            result = decoder.flush(out);
        }
        if (result.isError()) {
            throw notUtf8(name, bytes, in.position(), result.length(), out.flip());
        }
        return new SourceFile(name, withoutByteOrderMark(out.flip().toString()));
    }

    private static RejectedSourceException notUtf8(String name, byte[] bytes, int offset, int length,
                                                   CharSequence before) {
        String text = before.toString();
        int skipped = text.isEmpty() || text.charAt(0) != BYTE_ORDER_MARK ? 0 : 1;
        int line = 1;
        int lineStart = skipped;
        for (int i = skipped; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c == '\n' || c == '\r' && (i + 1 == text.length() || text.charAt(i + 1) != '\n')) {
                line++;
                lineStart = i + 1;
            }
        }
        // Columns count code points, as the lexer's do.
        int column = text.codePointCount(lineStart, text.length()) + 1;
        StringBuilder shown = new StringBuilder(length == 1 ? "byte" : "bytes");
        for (int i = offset; i < offset + length && i < bytes.length; i++) {
            shown.append(String.format(" 0x%02X", bytes[i] & 0xFF));
        }
        // The line is shown with U+FFFD in place of what cannot be read.
        SourceFile shownSource = new SourceFile(name,
                withoutByteOrderMark(new String(bytes, StandardCharsets.UTF_8)));
        Span span = new Span(line, column, 1);
        DiagnosticCode code = DiagnosticCode.NOT_UTF8;
        return new RejectedSourceException(new Diagnostic(code, shownSource, span, code.format(shown, offset)));
    }

    private static RejectedSourceException tooLarge(String name, String size) {
        DiagnosticCode code = DiagnosticCode.SOURCE_TOO_LARGE;
        return new RejectedSourceException(new Diagnostic(code, new SourceFile(name, ""), Span.NONE,
                code.format(size, Limits.MAX_SOURCE_BYTES)));
    }

    private static String withoutByteOrderMark(String text) {
        return text.isEmpty() || text.charAt(0) != BYTE_ORDER_MARK ? text : text.substring(1);
    }
}
