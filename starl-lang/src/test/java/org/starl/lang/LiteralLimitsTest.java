package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.geom.StarlText;

/**
 * Number literals at the edges of Int and Float: what the compiler accepts compiles with
 * javac and has the value Java gives it; what it refuses is L05, L06 or L07 at the literal,
 * exactly where javac would have refused the literal it becomes.
 */
class LiteralLimitsTest {
    private static final Duration BOUND = Duration.ofSeconds(60);

    /** Float literals the compiler accepts, at the edges of the double range. */
    private static final List<String> ACCEPTED_FLOATS = List.of("4.9e-324", "3e-324", "2.4703282292062328e-324",
            "2.2250738585072014e-308", "1.7976931348623157e308", "1.7976931348623158e308", "0.0", "000.000",
            "0e99999999999999999999", "0.0e-400", "00e5", "09.5", "1e-323");

    private static CompilationResult compile(String text) {
        return assertTimeoutPreemptively(BOUND, () -> new StarlCompiler().compile(new SourceFile("lit.starl", text),
                d -> { }));
    }

    private static List<String> runAndLog(String effect) {
        String program = "ranOnce: Bool = false\n\nonce()\n    pre !ranOnce\n    eff ranOnce = true\n"
                + effect.lines().map(line -> "        " + line + "\n").reduce("", String::concat);
        Robots group = assertTimeoutPreemptively(BOUND,
                () -> new Robots(Robots.compile("lit.starl", program), 1, List.of()));
        group.start().run(2);
        assertThat(group.robot(0).executor.stopReason()).isNull();
        return group.robot(0).log;
    }

    @Test
    void floatLiteralsAtTheEdgesCompileToTheValueJavaGivesThem() {
        StringBuilder effect = new StringBuilder();
        List<String> expected = new ArrayList<>();
        for (String literal : ACCEPTED_FLOATS) {
            effect.append("log(\"\" + ").append(literal).append(")\n");
            expected.add(StarlText.ofFloat(Double.parseDouble(literal)));
        }
        assertThat(runAndLog(effect.toString())).containsExactlyElementsOf(expected);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({
            "1e-400, L07",
            "2.5e-330, L07",
            "2e-324, L07",
            "2.4703282292062327e-324, L07",
            "0.00000000000000000000000000000000000000000000000000001e-300, L07",
            "1e99999999999999999999, L06",
            "1.7976931348623159e308, L06",
            "1e309, L06",
    })
    void aFloatLiteralThatIsNotAFiniteNonZeroDoubleIsRefusedWhereItStands(String literal, String code) {
        String text = "x: Float = 0.0\n\nshrink()\n    pre true\n    eff x = 1.0\n        x = " + literal + "\n";
        CompilationResult result = compile(text);
        assertThat(result.errors()).singleElement().satisfies(d -> {
            assertThat(d.code().code()).isEqualTo(code);
            assertThat(d.line()).isEqualTo(6);
            assertThat(d.column()).isEqualTo(13);
            assertThat(d.message()).startsWith("the number " + (literal.length() > 40
                    ? literal.substring(0, 24) + "..." + literal.substring(literal.length() - 8) : literal) + " is too");
        });
    }

    @Test
    void aFloatLiteralTooSmallAtTheTopLevelToo() {
        CompilationResult result = compile("f: Float = 1e-400\n\ngo()\n    pre true\n    eff log(f)\n");
        assertThat(result.errors()).singleElement().satisfies(d -> {
            assertThat(d.code()).isEqualTo(DiagnosticCode.FLOAT_LITERAL_TOO_SMALL);
            assertThat(d.headline()).isEqualTo("lit.starl:1:12: error[L07]: the number 1e-400 is too small for a Float (it would be 0)");
        });
    }

    @Test
    void theSmallestIntIsMinusAppliedToItsMagnitude() {
        assertThat(runAndLog("""
                log("" + -9223372036854775808)
                log("" + -09223372036854775808)
                log("" + (-9223372036854775808 + 1))
                log("" + (0 - -9223372036854775808))
                log("" + 9223372036854775807)
                log("" + 010)
                f: Float = -9223372036854775808
                log("" + f)
                """)).containsExactly("-9223372036854775808", "-9223372036854775808", "-9223372036854775807",
                "-9223372036854775808", "9223372036854775807", "10", StarlText.ofFloat(-9223372036854775808.0));
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
            "9223372036854775808 | 13",
            "-(9223372036854775808) | 15",
            "1 - 9223372036854775808 | 17",
            "99999999999999999999999999999999999999999999999999 | 13",
    })
    void anIntLiteralBeyondTheRangeIsL05AtTheLiteral(String expression, int column) {
        CompilationResult result = compile("x: Int = 0\n\ngo()\n    pre true\n    eff x = 1\n        x = " + expression + "\n");
        assertThat(result.errors()).singleElement().satisfies(d -> {
            assertThat(d.code()).isEqualTo(DiagnosticCode.INT_LITERAL_TOO_LARGE);
            assertThat(d.line()).isEqualTo(6);
            assertThat(d.column()).isEqualTo(column);
        });
    }
}
