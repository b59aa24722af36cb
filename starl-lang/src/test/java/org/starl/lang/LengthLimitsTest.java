package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.syntax.Limits;

/**
 * The length and count limits of docs/language.md ("Limits"): names, string literals,
 * parameters, the size of a source file and the number of diagnostics reported. At a limit a
 * program compiles through javac; beyond it, it is refused with a located error.
 */
class LengthLimitsTest {
    private static final Duration BOUND = Duration.ofSeconds(60);

    @TempDir
    Path dir;

    private static CompilationResult compile(String text) {
        return assertTimeoutPreemptively(BOUND, () -> new StarlCompiler().compile(new SourceFile("long.starl", text),
                d -> { }));
    }

    private static void compilesToAJar(String text) {
        CompilationResult result = compile(text);
        assertThat(result.errors()).isEmpty();
        assertThat(result.jar()).isPresent();
    }

    private static Diagnostic onlyError(CompilationResult result) {
        assertThat(result.errors()).hasSize(1);
        return result.errors().get(0);
    }

    @Test
    void aNameOf255CharactersCompilesAndOneOf256IsL08AtTheName() {
        String longest = "v" + "_".repeat(Limits.MAX_NAME_LENGTH - 2) + "1";
        compilesToAJar("fun " + longest + "(" + longest + ": Int): Int\n    return " + longest + "\nend\n\n"
                + longest + "()\n    pre " + longest + "(1) > 0\n    eff log(" + longest + "(2))\n");
        String tooLong = longest + "2";
        Diagnostic error = onlyError(compile("x: Int = 0\n\ngo()\n    pre true\n    eff x = 1; " + tooLong + ": Int = 2\n"));
        assertThat(error.code()).isEqualTo(DiagnosticCode.NAME_TOO_LONG);
        assertThat(error.headline()).isEqualTo("long.starl:5:16: error[L08]: this name is 256 characters long; a name has at most 255");
    }

    @Test
    void aStringOf16384CharactersCompilesAndOneMoreIsL09AtTheString() {
        // Three bytes each in the class file: the longest string of the widest characters still fits.
        String widest = "\u20ac".repeat(Limits.MAX_STRING_LENGTH - 2) + "\\n\\\"";
        compilesToAJar("s: String = \"" + widest + "\"\n\ngo()\n    pre true\n    eff log(s)\n");
        String tooLong = "a".repeat(Limits.MAX_STRING_LENGTH) + "\\\\";
        Diagnostic error = onlyError(compile("s: String = \"\"\n\ngo()\n    pre true\n    eff log(s)\n        s = \""
                + tooLong + "\"\n"));
        assertThat(error.code()).isEqualTo(DiagnosticCode.STRING_TOO_LONG);
        assertThat(error.headline()).isEqualTo(
                "long.starl:6:13: error[L09]: this string is 16385 characters long; a string literal holds at most 16384");
    }

    private static String function(int parameters) {
        String params = IntStream.range(0, parameters).mapToObj(i -> "p" + i + ": Float")
                .collect(Collectors.joining(", "));
        String args = IntStream.range(0, parameters).mapToObj(i -> i + ".5").collect(Collectors.joining(", "));
        return "fun sum(" + params + "): Float\n    return p0 + p" + (parameters - 1) + "\nend\n\n"
                + "go()\n    pre true\n    eff log(sum(" + args + "))\n";
    }

    @Test
    void aFunctionOf64FloatParametersCompilesAndOneOf65IsS09AtTheParameterTooMany() {
        // Floats take two slots of a Java method each: 64 of them and the program object fit in 255.
        compilesToAJar(function(Limits.MAX_PARAMETERS));
        String text = function(Limits.MAX_PARAMETERS + 1);
        Diagnostic error = onlyError(compile(text));
        assertThat(error.code()).isEqualTo(DiagnosticCode.TOO_MANY_PARAMETERS);
        assertThat(error.line()).isEqualTo(1);
        assertThat(error.column()).isEqualTo(text.indexOf("p64:") + 1);
        assertThat(error.message()).isEqualTo("function 'sum' has 65 parameters, more than the 64 a function may have");
    }

    @Test
    void aSourceOfAtMost1MiBIsReadAndALargerOneIsRefusedByItsSizeBeforeItIsRead() throws IOException {
        Path fits = dir.resolve("fits.starl");
        String program = "go()\n    pre true\n    eff log(1)\n";
        String filler = "// " + "x".repeat(1000) + "\n";
        StringBuilder text = new StringBuilder(program);
        while (text.length() + filler.length() <= Limits.MAX_SOURCE_BYTES) {
            text.append(filler);
        }
        text.append("/".repeat(Limits.MAX_SOURCE_BYTES - text.length()));
        Files.writeString(fits, text);
        assertThat(Files.size(fits)).isEqualTo(Limits.MAX_SOURCE_BYTES);
        SourceFile read = assertTimeoutPreemptively(BOUND, () -> StarlCompiler.read(fits));
        assertThat(read.text()).hasSize(Limits.MAX_SOURCE_BYTES);

        // Sparse: 8 GiB that cost nothing on the disk, and that no array could hold if the file were read.
        Path huge = dir.resolve("huge.starl");
        try (RandomAccessFile file = new RandomAccessFile(huge.toFile(), "rw")) {
            file.setLength(8L << 30);
        }
        RejectedSourceException refused = assertTimeoutPreemptively(Duration.ofSeconds(10),
                () -> catchThrowableOfType(RejectedSourceException.class, () -> StarlCompiler.read(huge)));
        assertThat(refused.diagnostic().code()).isEqualTo(DiagnosticCode.SOURCE_TOO_LARGE);
        assertThat(refused.diagnostic().headline()).isEqualTo(huge + ":1:1: error[L11]: this file is too large: "
                + (8L << 30) + " bytes, more than the 1048576 a source file may have");

        Path oneMore = dir.resolve("one-more.starl");
        Files.writeString(oneMore, text + "/");
        assertThat(catchThrowableOfType(RejectedSourceException.class, () -> StarlCompiler.read(oneMore))
                .diagnostic().message()).contains("1048577 bytes");
    }

    @Test
    void theDiagnosticsOfOneCompilationStopAtAHundredAndTheRestAreCounted() {
        StringBuilder effect = new StringBuilder("log(nope0)");
        for (int i = 1; i < 150; i++) {
            effect.append("\n        log(nope").append(i).append(')');
        }
        List<Diagnostic> heard = new ArrayList<>();
        CompilationResult result = assertTimeoutPreemptively(BOUND, () -> new StarlCompiler().generateJava(
                new SourceFile("many.starl", "go()\n    pre true\n    eff " + effect + "\n"), heard::add));
        assertThat(heard).hasSize(100);
        assertThat(result.diagnostics()).isEqualTo(heard);
        assertThat(heard.get(99).headline()).isEqualTo("many.starl:102:13: error[N01]: 'nope99' is not declared");
        assertThat(result.errorCount()).isEqualTo(150);
        assertThat(result.unreportedCount()).isEqualTo(50);
        assertThat(result.succeeded()).isFalse();
    }

    @Test
    void aDiagnosticOnAHugeLineShowsTheLineRoundTheColumnOnly() {
        String line = "x: String = \"" + "a".repeat(10_000) + "\" + nope";
        Diagnostic error = onlyError(compile(line + "\n\ngo()\n    pre true\n    eff log(x)\n"));
        String[] shown = error.format().split(System.lineSeparator());
        assertThat(shown).hasSize(3);
        assertThat(shown[0]).isEqualTo("long.starl:1:" + (line.indexOf("nope") + 1) + ": error[N01]: 'nope' is not declared");
        assertThat(shown[1]).startsWith("...").endsWith("aaa\" + nope").hasSizeLessThan(210);
        assertThat(shown[2].indexOf('^')).isEqualTo(shown[1].indexOf("nope"));
        assertThat(shown[2]).endsWith("^~~~");
        assertThat(error.format().getBytes(StandardCharsets.UTF_8).length).isLessThan(600);
    }
}
