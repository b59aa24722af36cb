package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.IntFunction;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.syntax.Limits;

/**
 * The nesting limits of docs/language.md ("Limits"), for every shape of nesting: a program
 * exactly at the limit compiles to a jar, even when asked for from a thread with a small
 * stack; one level more is error S08 at the place that goes beyond.
 */
class NestingLimitsTest {
    private static final Duration BOUND = Duration.ofSeconds(60);
    private static final int E = Limits.MAX_EXPRESSION_DEPTH;
    private static final int S = Limits.MAX_STATEMENT_DEPTH;

    /** A shape of nesting: the program nested {@code n} levels deep, and where S08 points when n is one too many. */
    record Shape(String name, int limit, IntFunction<String> program, Location beyond) {
        @Override
        public String toString() {
            return name;
        }
    }

    /** Where the diagnostic must point in the program one level beyond the limit. */
    @FunctionalInterface
    interface Location {
        int[] of(String program);
    }

    private static String effect(String declarations, String effect) {
        return declarations + "\n\ngo()\n    pre true\n    eff " + effect + "\n";
    }

    /** The line and column of the {@code n}-th occurrence of {@code token} in {@code text}. */
    private static Location nth(String token, int n) {
        return text -> {
            int at = -1;
            for (int i = 0; i < n; i++) {
                at = text.indexOf(token, at + 1);
            }
            return lineColumn(text, at);
        };
    }

    private static Location shifted(Location location, int columns) {
        return text -> {
            int[] at = location.of(text);
            return new int[] {at[0], at[1] + columns};
        };
    }

    private static Location first(String token) {
        return nth(token, 1);
    }

    private static int[] lineColumn(String text, int index) {
        assertThat(index).as("the token is in the program").isNotNegative();
        int line = 1;
        int lineStart = 0;
        for (int i = 0; i < index; i++) {
            if (text.charAt(i) == '\n') {
                line++;
                lineStart = i + 1;
            }
        }
        return new int[] {line, index - lineStart + 1};
    }

    private static String nestedBlocks(int n, String opener, String innermost) {
        StringBuilder text = new StringBuilder("x: Int = 0\nxs: Int[]\n\ngo()\n    pre true\n    eff x = 0\n");
        for (int level = 0; level < n; level++) {
            text.append("    ".repeat(level + 2)).append(opener.replace("#", Integer.toString(level))).append('\n');
        }
        text.append("    ".repeat(n + 2)).append(innermost).append('\n');
        for (int level = n - 1; level >= 0; level--) {
            text.append("    ".repeat(level + 2)).append("end\n");
        }
        return text.toString();
    }

    /** A function's statements, like an effect's, are enclosed by none. */
    private static String nestedInAFunction(int n) {
        StringBuilder text = new StringBuilder("x: Int = 0\n\nfun f(): Int\n");
        for (int level = 0; level < n; level++) {
            text.append("    ".repeat(level + 1)).append("while x < ").append(level).append('\n');
        }
        text.append("    ".repeat(n + 1)).append("x = x + 1\n");
        for (int level = n - 1; level >= 0; level--) {
            text.append("    ".repeat(level + 1)).append("end\n");
        }
        return text.append("    return x\nend\n\ngo()\n    pre true\n    eff log(f())\n").toString();
    }

    private static String elseifs(int n) {
        StringBuilder text = new StringBuilder("x: Int = 0\n\ngo()\n    pre true\n    eff if x == 0 then\n            x = 1\n");
        for (int i = 1; i <= n; i++) {
            text.append("        elseif x == ").append(i).append(" then\n            x = ").append(i + 1).append('\n');
        }
        return text.append("        end\n").toString();
    }

    static Stream<Shape> shapes() {
        return Stream.of(
                new Shape("calls", E, n -> effect("x: Float = " + "abs(".repeat(n) + "1.0" + ")".repeat(n), "log(x)"),
                        nth("(", E + 1)),
                new Shape("parentheses", E, n -> effect("x: Int = " + "(".repeat(n) + "1" + ")".repeat(n), "log(x)"),
                        nth("(", E + 1)),
                new Shape("indexing", E, n -> effect("xs: Int[]\nx: Int = " + "xs[".repeat(n) + "0" + "]".repeat(n),
                        "log(x)"), shifted(nth("xs[", E + 1), 2)),
                new Shape("not", E, n -> effect("x: Bool = " + "!".repeat(n) + "true", "log(x)"), nth("!", E + 1)),
                new Shape("not as a word", E, n -> effect("x: Bool = " + "not ".repeat(n) + "true", "log(x)"),
                        nth("not", E + 1)),
                new Shape("unary minus", E, n -> effect("x: Int = " + "- ".repeat(n) + "1", "log(x)"), nth("-", E + 1)),
                new Shape("a chain of +", E, n -> effect("x: Int = 1" + " + 1".repeat(n), "log(x)"), first("1 +")),
                new Shape("a chain of &&", E, n -> effect("x: Bool = true" + " && true".repeat(n), "log(x)"),
                        first("true &&")),
                new Shape("a chain of string +", E, n -> effect("x: String = \"a\"" + " + 1".repeat(n), "log(x)"),
                        first("\"a\"")),
                new Shape("one-line ifs", S, n -> effect("x: Int = 0", "if x < 9 then ".repeat(n) + "x = 1"),
                        first("x = 1")),
                new Shape("ifs", S, n -> nestedBlocks(n, "if x < # then", "x = 1"), first("x = 1")),
                new Shape("while loops", S, n -> nestedBlocks(n, "while x < #", "x = x + 1"), first("x = x + 1")),
                new Shape("for loops", S, n -> nestedBlocks(n, "for i# = 0 to 1", "x = x + 1"), first("x = x + 1")),
                new Shape("foreach loops", S, n -> nestedBlocks(n, "foreach e# in xs", "x = x + 1"), first("x = x + 1")),
                new Shape("loops in a function", S, NestingLimitsTest::nestedInAFunction, first("x = x + 1")),
                // An if among the effect's statements holds the statements of its n-th elseif n + 1 levels deep.
                new Shape("elseifs", S - 1, NestingLimitsTest::elseifs, first("x = " + (S + 1))));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("shapes")
    void atTheLimitAProgramCompilesToAJar(Shape shape) {
        String text = shape.program().apply(shape.limit());
        CompilationResult result = assertTimeoutPreemptively(BOUND, () -> onASmallStack(
                () -> new StarlCompiler().compile(new SourceFile("deep.starl", text), d -> { })));
        assertThat(result.errors()).as(shape.name()).isEmpty();
        assertThat(result.succeeded()).isTrue();
        assertThat(result.jar()).isPresent();
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("shapes")
    void oneLevelBeyondTheLimitIsS08WhereItGoesBeyond(Shape shape) {
        String text = shape.program().apply(shape.limit() + 1);
        CompilationResult result = assertTimeoutPreemptively(BOUND,
                () -> new StarlCompiler().generateJava(new SourceFile("deep.starl", text), d -> { }));
        int[] at = shape.beyond().of(text);
        assertThat(result.errors()).as(shape.name()).singleElement().satisfies(d -> {
            assertThat(d.code()).isEqualTo(DiagnosticCode.TOO_DEEP);
            assertThat(d.message()).endsWith("nests more than " + (shape.limit() == E ? E : S)
                    + " levels deep, more than the compiler takes; split it up");
            assertThat(new int[] {d.line(), d.column()}).as(d.headline()).containsExactly(at);
        });
    }

    static Stream<Arguments> farBeyond() {
        int n = 300_000;
        return Stream.of(
                Arguments.of("parentheses", effect("x: Int = " + "(".repeat(n) + "1" + ")".repeat(n), "log(x)"), 1, 10 + E),
                Arguments.of("not", effect("x: Bool = " + "!".repeat(n) + "true", "log(x)"), 1, 11 + E),
                Arguments.of("a chain of +", effect("x: Int = 1" + "+1".repeat(n), "log(x)"), 1, 10),
                Arguments.of("one-line ifs", effect("x: Int = 0", "if true then ".repeat(n / 10) + "x = 1"), 5,
                        9 + 13 * (S + 1)),
                Arguments.of("elseifs", "x: Int = 0\n\ngo()\n    pre true\n    eff if x == 0 then\n"
                        + " elseif true then\n".repeat(n / 10) + "        end\n", 6 + S, 2));
    }

    /** Nesting far beyond the limits, as a hostile file may have it: refused quickly, where it first goes beyond. */
    @ParameterizedTest(name = "{0}")
    @MethodSource("farBeyond")
    void nestingFarBeyondTheLimitsIsRefusedWhereItFirstGoesBeyond(String name, String text, int line, int column) {
        CompilationResult result = assertTimeoutPreemptively(BOUND,
                () -> new StarlCompiler().generateJava(new SourceFile("hostile.starl", text), d -> { }));
        assertThat(result.errors()).as(name).singleElement().satisfies(d -> {
            assertThat(d.code()).isEqualTo(DiagnosticCode.TOO_DEEP);
            assertThat(new int[] {d.line(), d.column()}).as(d.headline()).containsExactly(line, column);
        });
    }

    @Test
    void bothLimitsAtOnceStillCompile() {
        // The deepest statement of the deepest nesting holds the deepest expression.
        String expression = "abs(".repeat(E) + "1.0" + ")".repeat(E);
        String text = nestedBlocks(S, "while x < #", "y: Float = " + expression);
        CompilationResult result = assertTimeoutPreemptively(BOUND, () -> onASmallStack(
                () -> new StarlCompiler().compile(new SourceFile("deepest.starl", text), d -> { })));
        assertThat(result.errors()).isEmpty();
        assertThat(result.jar()).isPresent();
    }

    /** Runs {@code work} on a thread with a 256 KB stack, where javac alone overflowed at 300 nested calls. */
    private static CompilationResult onASmallStack(java.util.function.Supplier<CompilationResult> work)
            throws InterruptedException {
        AtomicReference<CompilationResult> result = new AtomicReference<>();
        AtomicReference<Throwable> failure = new AtomicReference<>();
        Thread small = new Thread(null, () -> {
            try {
                result.set(work.get());
            } catch (Throwable t) {
                failure.set(t);
            }
        }, "small-stack", 256 * 1024);
        small.start();
        small.join();
        assertThat(failure.get()).as("no failure on the small stack").isNull();
        return result.get();
    }
}
