package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.SourceFile;

/** The line rules and the form of diagnostics. */
class SyntaxTest {

    private static List<Diagnostic> diagnostics(String text) {
        return new StarlCompiler().generateJava(new SourceFile("t.starl", text), d -> { }).diagnostics();
    }

    @Test
    void aLineEndingInAnOperatorCommaOrOpeningBracketContinues() {
        assertThat(diagnostics("""
                x: Int = 1 +
                    2
                fun f(a: Int,
                      b: Int): Int
                    return max(a,
                        b) * x
                end

                go()
                    pre f(1, 2) > 0 &&
                        x < 10
                    eff
                        x = x + 1
                        log("x is " +
                            x)
                """)).isEmpty();
    }

    @Test
    void blankLinesCommentsAndSemicolonsDoNotMatter() {
        assertThat(diagnostics("""
                // a comment

                x: Int = 1 /* inline */

                go()
                    /* between */ pre x > 0 // trailing
                    eff x = 2;

                        x = 3; x = 4;
                """)).isEmpty();
    }

    @Test
    void typeNamesAreCaseInsensitive() {
        assertThat(diagnostics("a: int = 1\nb: FLOAT = 2.0\nc: bool\nd: string\ne: itemposition\nf: INT[]\n\ngo()\n"
                + "    pre c\n    eff log(a + b)\n")).isEmpty();
    }

    @Test
    void aDiagnosticShowsTheLineAndACaretUnderTheToken() {
        Diagnostic d = diagnostics("target: ItemPosition\n\ngo()\n    pre true\n    eff doReachAvoid(tagret, 0)\n").get(0);
        assertThat(d.format().replace(System.lineSeparator(), "\n")).isEqualTo("""
                t.starl:5:22: error[N01]: 'tagret' is not declared; did you mean 'target'?
                    eff doReachAvoid(tagret, 0)
                                     ^~~~~~""");
    }

    @Test
    void theCaretKeepsTabsSoThatItLinesUp() {
        Diagnostic d = diagnostics("go()\n\tpre true\n\teff log(nope)\n").get(0);
        assertThat(d.column()).isEqualTo(10);
        assertThat(d.format().replace(System.lineSeparator(), "\n")).endsWith("\teff log(nope)\n\t        ^~~~");
    }

    @Test
    void aDiagnosticAtTheEndOfTheFileStillHasALineAndAColumn() {
        Diagnostic d = diagnostics("fun f(): Int\n    return 1\n").get(0);
        assertThat(d.message()).isEqualTo("expected 'end' to close the function 'f' that starts on line 1, found the end of the file");
        assertThat(d.line()).isEqualTo(2);
        assertThat(d.column()).isPositive();
    }

    @Test
    void anEmptyProgramIsOnlyAWarning() {
        List<Diagnostic> found = diagnostics("");
        assertThat(found).singleElement().satisfies(d -> {
            assertThat(d.isError()).isFalse();
            assertThat(d.line()).isEqualTo(1);
        });
    }

    @Test
    void recoveryAtTheEndOfAFileWithoutALineBreakIsADiagnostic() {
        // ANTLR conjures the missing line break from the file's last token, which LineTokens made up.
        List<Diagnostic> found = diagnostics("go()\n    pre true\n    eff for i = 0 to 2");
        assertThat(found).isNotEmpty().allSatisfy(d -> assertThat(d.isError()).isTrue());
    }
}
