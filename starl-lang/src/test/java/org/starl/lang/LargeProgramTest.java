package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.program.StarlProgram;

/**
 * Programs far larger than the class-file format allows one method or one class to hold
 * (64 KB of bytecode, 65,535 constants) compile, because the generator splits them, and run
 * as written: each case sums, counts or prints something that only the whole program gets
 * right. Sizes cross the limits clearly but stay quick; the timings of larger ones are the
 * compiler benchmark's.
 */
class LargeProgramTest {
    private static final Duration GENEROUS = Duration.ofSeconds(60);

    /** Compiles within the time bound, checking that the result is a jar, and loads the program. */
    static Class<? extends StarlProgram> compile(String name, String text) {
        return assertTimeoutPreemptively(GENEROUS, () -> {
            StringBuilder errors = new StringBuilder();
            CompilationResult result = new StarlCompiler().compile(new SourceFile(name, text),
                    d -> errors.append(d.format()).append('\n'));
            assertThat(result.succeeded()).as("compiles:\n%s", errors).isTrue();
            assertThat(result.jar()).isPresent();
            return result.loadProgram(LargeProgramTest.class.getClassLoader());
        });
    }

    static Robots.Robot run(Class<? extends StarlProgram> type, int iterations) {
        Robots group = new Robots(type, 1, List.of());
        group.start().run(iterations);
        Robots.Robot robot = group.robot(0);
        assertThat(robot.executor.stopReason()).isNull();
        return robot;
    }

    private static String lines(int count, java.util.function.IntFunction<String> line) {
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < count; i++) {
            text.append(line.apply(i)).append('\n');
        }
        return text.toString();
    }

    /** 2,000 statements need parts in one class of their own; 10,000 a chain of such classes. */
    @ParameterizedTest
    @ValueSource(ints = {2_000, 10_000})
    void aLongEffectRunsInPartsAndKeepsItsLocals(int n) {
        String program = "x: Int = 0\ny: Int = 5\nfin: Bool = false\n\nadd()\n    pre !fin\n"
                + "    eff t: Int = 1\n"
                + "        log(\"global y \" + y)\n"
                + "        y: Int = 100\n"
                + lines(n, i -> "        x = x + " + (i + 1) + " * t")
                + "        t = 2\n"
                + "        x = x + t + y\n"
                + "        log(\"x \" + x)\n"
                + "        fin = true\n";
        Robots.Robot robot = run(compile("long-effect.starl", program), 3);
        long sum = (long) n * (n + 1) / 2;
        // The local y hides the global only from its declaration on, in every part.
        assertThat(robot.log).containsExactly("global y 5", "x " + (sum + 2 + 100));
    }

    @Test
    void aLongFunctionRunsInPartsReturnsFromTheMiddleAndRecurses() {
        int n = 3_000;
        StringBuilder body = new StringBuilder("    acc: Int = 0\n");
        for (int i = 1; i <= n; i++) {
            body.append("    acc = acc + ").append(i).append('\n');
            if (i == n / 2) {
                // A return from inside a loop, in a part that is neither the first nor the last.
                body.append("    if n == stop then\n        for i = 1 to 3\n")
                        .append("            if i == 2 then return acc + 1000000 * i\n        end\n    end\n");
            }
        }
        String program = "fin: Bool = false\n\nfun big(n: Int, stop: Int): Int\n" + body
                + "    if n > 0 then acc = acc + big(n - 1, stop)\n    return acc\nend\n\n"
                + "go()\n    pre !fin\n    eff log(\"r \" + big(2, -1) + \" \" + big(1, 1))\n        fin = true\n";
        Robots.Robot robot = run(compile("long-function.starl", program), 3);
        long sum = (long) n * (n + 1) / 2;
        long half = (long) (n / 2) * (n / 2 + 1) / 2;
        assertThat(robot.log).containsExactly("r " + 3 * sum + " " + (half + 2_000_000));
    }

    @Test
    void loopAndBranchBodiesTooLargeForAMethodRunInInnerParts() {
        int n = 2_500;
        String adds = lines(n, i -> "            s = s + k");
        // A sharedsw list's loop variable is a list: the loop copies each slot into it.
        String program = "fin: Bool = false\npid: Int = getId()\nsharedsw rows[pid]: Int[]\n\n"
                + "fun find(limit: Int): Int\n    s: Int = 0\n    k: Int = 1\n    while true\n" + adds
                + "            if s >= limit then return s * 10\n    end\nend\n\n"
                + "go()\n    pre !fin\n    eff s: Int = 0\n        k: Int = 1\n"
                + "        if s == 0 then\n" + adds.replace("            ", "            ") + "        else\n"
                + "            k = 99\n        end\n        log(\"if \" + s + \" \" + k)\n"
                + "        for i = 1 to 3\n            k = i\n            t: Int = i * 2\n" + adds
                + "            s = s + t\n        end\n        log(\"for \" + s)\n"
                + "        row: Int[]\n        row.add(1)\n        row.add(2)\n        rows[pid] = row\n"
                + "        foreach r in rows\n            k = r[1]\n" + adds + "            r.add(7)\n"
                + "            log(\"each \" + r)\n        end\n        log(\"foreach \" + s + \" \" + rows)\n"
                + "        log(\"find \" + find(" + (2 * n + 1) + "))\n        fin = true\n";
        Robots.Robot robot = run(compile("long-bodies.starl", program), 3);
        long afterIf = n;
        long afterFor = afterIf + (long) n * (1 + 2 + 3) + 2 + 4 + 6;
        long afterForeach = afterFor + n * 2L;
        assertThat(robot.log).containsExactly("if " + afterIf + " 1", "for " + afterFor, "each [1, 2, 7]",
                "foreach " + afterForeach + " [[1, 2]]", "find " + 3L * n * 10);
    }

    /** 25,000: past the 20,000 that the program class holds itself. */
    @Test
    void manyVariablesAreInitialisedInOrder() {
        int n = 25_000;
        String program = "v0: Int = 1\n"
                + lines(n - 1, i -> "v" + (i + 1) + ": Int = v" + i + " + 1")
                + "names: String[]\nlast: String = \"end\"\nfin: Bool = false\n\n"
                + "check()\n    pre !fin\n    eff log(\"\" + v0 + \" \" + v" + (n / 2) + " + \" \" + v" + (n - 1)
                + " + \" \" + names.size() + \" \" + last)\n        fin = true\n";
        Robots.Robot robot = run(compile("many-variables.starl", program), 3);
        assertThat(robot.log).containsExactly("1 " + (n / 2 + 1) + " " + n + " 0 end");
    }

    @Test
    void anEnumOfTenThousandValuesComparesAndPrintsByName() {
        int n = 10_000;
        List<String> values = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            values.add("c" + i);
        }
        String program = "m: enum{" + String.join(", ", values) + "} = c1\nfirst: Bool = true\n\n"
                + "step()\n    pre first\n    eff log(\"m \" + m)\n        m = c9999\n"
                + "        if m == c9999 && m != c0 then log(\"now \" + m)\n        first = false\n";
        Robots.Robot robot = run(compile("large-enum.starl", program), 3);
        assertThat(robot.log).containsExactly("m c1", "now c9999");
    }

    @Test
    void threeThousandBlocksEachFireInTurn() {
        int n = 3_000;
        // The last block's effect is long enough to be a class of its own, inside a class of blocks.
        String program = "x: Int = " + (n - 5) + "\ny: Int = 0\n\nfun next(v: Int): Int\n    return v + 1\nend\n\n"
                + lines(n - 1, i -> "b" + i + "()\n    pre x == " + i + "\n    eff x = next(x)\n        log(\"b" + i + " \" + x)\n")
                + "b" + (n - 1) + "()\n    pre x == " + (n - 1) + "\n    eff x = next(x)\n        k: Int = 2\n"
                + lines(2_000, i -> "        y = y + k")
                + "        log(\"b" + (n - 1) + " \" + x + \" \" + y)\n";
        Robots.Robot robot = run(compile("many-blocks.starl", program), 8);
        assertThat(robot.log).containsExactly("b2995 2996", "b2996 2997", "b2997 2998", "b2998 2999", "b2999 3000 4000");
        assertThat(robot.blocks).containsExactly("b2995", "b2996", "b2997", "b2998", "b2999");
    }

    /**
     * A class file holds line numbers of 16 bits; the generated Java of 6,000 blocks runs past
     * line 65,536, and an error in the last block still names its StarL line, not another.
     */
    @Test
    void aRunTimeErrorPastJavaLine65536NamesItsStarlLine() {
        int n = 6_000;
        String program = "x: Int = " + (n - 2) + "\nxs: Int[]\n\n"
                + lines(n - 1, i -> "b" + i + "()\n    pre x == " + i + "\n    eff x = x + 1\n        log(\"b" + i + "\")\n")
                + "b" + (n - 1) + "()\n    pre x == " + (n - 1) + "\n    eff log(\"last\")\n        x = xs[x]\n";
        int failing = 3 + 5 * n - 1;
        String java = new StarlCompiler().generateJava(new SourceFile("past-65536.starl", program), d -> { })
                .java().orElseThrow().source();
        assertThat(java.lines().count()).isGreaterThan(65_536);
        Robots group = new Robots(compile("past-65536.starl", program), 1, List.of());
        group.start().run(4);
        Robots.Robot robot = group.robot(0);
        String reason = "program 'past-65536' stopped: run-time error at past-65536.starl:" + failing + " in block 'b"
                + (n - 1) + "': index " + (n - 1) + " is out of range for xs (size 0)";
        assertThat(robot.executor.stopReason()).isEqualTo(reason);
        assertThat(robot.log).containsExactly("b5998", "last", reason);
    }

    @Test
    void anAtomicBlockAmongManyIsListedAsAtomic() {
        String program = "x: Int = 0\n\n" + lines(300, i -> "b" + i + "()\n    pre x == " + i + "\n    eff x = x + 1\n")
                + "atomic rare()\n    pre x < 0\n    eff x = 0\n";
        CompilationResult result = assertTimeoutPreemptively(GENEROUS,
                () -> new StarlCompiler().compile(new SourceFile("atomic-among-many.starl", program), d -> { }));
        assertThat(result.succeeded()).isTrue();
        assertThat(result.java().orElseThrow().source()).contains("blocks.add(new Block(\"rare\", one, one, true));");
    }

    @Test
    void fourThousandSharedVariablesAreDeclaredUnderTheirNames() {
        int n = 4_000;
        String program = lines(n, i -> "sharedmw s" + i + ": Int = " + i)
                + "fin: Bool = false\n\nread()\n    pre !fin\n    eff s" + (n - 1) + " = s" + (n - 1) + " + s1\n"
                + "        log(\"\" + s0 + \" \" + s" + (n - 1) + ")\n        fin = true\n";
        Robots.Robot robot = run(compile("many-shared.starl", program), 3);
        assertThat(robot.log).containsExactly("0 " + n);
        assertThat(robot.shared.view()).containsKey("s" + (n - 1));
    }

    @Test
    void stringLiteralsBeyondTheConstantPoolsLimitPrintWhole() {
        // In the class file's modified UTF-8 a piece takes 14 bytes (é 2, € 3, the emoji's pair of
        // surrogates 6): a literal within the language's 16,384 characters holds 28,000 bytes, and
        // four joined by + (which javac folds into one constant) pass the constant pool's 65,535.
        String piece = "aé€😀\\\"\\n";
        String literal = "\"" + piece.repeat(2_000) + "\"";
        String text = String.join(" + ", literal, literal, literal, literal);
        String expected = "aé€😀\"\n".repeat(8_000);
        String medium = "m".repeat(9_000);
        String program = "s: String = " + text + "\nfin: Bool = false\n\nshow()\n    pre !fin\n"
                + "    eff log(s)\n"
                + "        t: String = \"" + medium + "\" + \"" + medium + "\" + \"" + medium + "\" + fin + \""
                + medium + "\" + 7\n"
                + "        log(t)\n"
                + "        log(" + text + " + t)\n"
                + "        fin = true\n";
        Robots.Robot robot = run(compile("long-literal.starl", program), 3);
        String t = medium + medium + medium + "false" + medium + "7";
        assertThat(robot.log).containsExactly(expected, t, expected + t);
    }
}
