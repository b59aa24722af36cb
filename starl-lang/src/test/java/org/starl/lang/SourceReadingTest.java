package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.SourceFile;

/**
 * A source that is not UTF-8 is refused with error L10 at the line and column of its first
 * malformed byte sequence, which the message names with its offset in the file.
 */
class SourceReadingTest {
    @TempDir
    Path dir;

    private Diagnostic refusal(byte[]... parts) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        for (byte[] part : parts) {
            bytes.write(part);
        }
        Path file = dir.resolve("bad.starl");
        Files.write(file, bytes.toByteArray());
        RejectedSourceException refused = assertTimeoutPreemptively(Duration.ofSeconds(60),
                () -> catchThrowableOfType(RejectedSourceException.class, () -> StarlCompiler.read(file)));
        assertThat(refused).as("refused").isNotNull();
        assertThat(refused.diagnostic().code()).isEqualTo(DiagnosticCode.NOT_UTF8);
        assertThat(refused.getMessage()).isEqualTo(refused.diagnostic().headline());
        return refused.diagnostic();
    }

    private static byte[] utf8(String text) {
        return text.getBytes(StandardCharsets.UTF_8);
    }

    private static byte[] bytes(int... values) {
        byte[] out = new byte[values.length];
        for (int i = 0; i < values.length; i++) {
            out[i] = (byte) values[i];
        }
        return out;
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
            "a byte that starts no sequence | FF        | byte 0xFF",
            "a Latin-1 letter               | E9 22     | byte 0xE9",
            "an overlong encoding of '/'    | C0 AF     | byte 0xC0",
            "an encoded surrogate           | ED A0 80  | bytes 0xED 0xA0 0x80",
            "a sequence cut short           | E2 82 22  | bytes 0xE2 0x82",
    })
    void theFirstMalformedSequenceIsLocatedByLineColumnAndOffset(String what, String hex, String shown) throws IOException {
        String before = "x: Int = 1\ny: String = \"caf\u00e9 \uD83D\uDE00 ";
        String[] values = hex.split(" ");
        byte[] bad = new byte[values.length];
        for (int i = 0; i < values.length; i++) {
            bad[i] = (byte) Integer.parseInt(values[i], 16);
        }
        Diagnostic d = refusal(utf8(before), bad, utf8("\"\n\ngo()\n    pre true\n    eff log(y)\n"));
        // Line 2: 'y: String = "' is 13 characters, then 'café 😀 ', 7 code points (the emoji one).
        int offset = utf8(before).length;
        assertThat(d.headline()).isEqualTo(dir.resolve("bad.starl") + ":2:21: error[L10]: this file is not UTF-8 text: "
                + shown + " at byte offset " + offset + " cannot be read as UTF-8");
        assertThat(d.format()).contains("y: String = \"caf\u00e9 \uD83D\uDE00 \uFFFD");
    }

    @Test
    void aByteOrderMarkIsNoColumnButCountsInTheOffset() throws IOException {
        Diagnostic d = refusal(bytes(0xEF, 0xBB, 0xBF), utf8("x: Int = 1 "), bytes(0x80));
        assertThat(d.line()).isEqualTo(1);
        assertThat(d.column()).isEqualTo(12);
        assertThat(d.message()).contains("byte 0x80 at byte offset 14 ");
    }

    @Test
    void lineBreaksOfEveryKindCountAsTheLexerCountsThem() throws IOException {
        Diagnostic d = refusal(utf8("a: Int = 1\r\nb: Int = 2\rc: Int = 3\nd: Int = "), bytes(0xFE));
        assertThat(d.line()).isEqualTo(4);
        assertThat(d.column()).isEqualTo(10);
    }

    @Test
    void aTruncatedSequenceAtTheEndOfTheFileIsFoundToo() throws IOException {
        Diagnostic d = refusal(utf8("x: String = \"ab"), bytes(0xF0, 0x9F, 0x98));
        assertThat(d.line()).isEqualTo(1);
        assertThat(d.column()).isEqualTo(16);
        assertThat(d.message()).contains("bytes 0xF0 0x9F 0x98 at byte offset 15 ");
    }

    @Test
    void aUtf8FileWithAByteOrderMarkReadsWithoutIt() throws IOException {
        Path file = dir.resolve("good.starl");
        Files.write(file, new byte[] {(byte) 0xEF, (byte) 0xBB, (byte) 0xBF, 'x', ':', ' ', 'I', 'n', 't'});
        SourceFile read = StarlCompiler.read(file);
        assertThat(read.text()).isEqualTo("x: Int");
        assertThat(read.name()).isEqualTo(file.toString());
    }
}
