package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** What compiled programs do: small programs run on a manual clock, observed through their log. */
class SemanticsTest {

    /** Runs {@code effect} once, as the effect of a block that fires once, on robot 0 of {@code bots}. */
    private static Robots.Robot runOnce(String declarations, String effect, int bots) {
        String program = declarations + "\nranOnce: Bool = false\n\nonce()\n    pre !ranOnce\n    eff ranOnce = true\n"
                + effect.lines().map(line -> "        " + line + "\n").reduce("", String::concat);
        Robots group = new Robots(Robots.compile("snippet.starl", program), bots, List.of());
        group.start().run(2);
        return group.robot(0);
    }

    private static List<String> log(String declarations, String effect) {
        Robots.Robot robot = runOnce(declarations, effect, 1);
        assertThat(robot.executor.stopReason()).isNull();
        return robot.log;
    }

    @Test
    void valuesPrintAsTheLanguageSays() {
        assertThat(log("", """
                log("" + 16.0)
                log("" + 16.25 + " " + (0.1 + 0.2))
                log("n=" + 42 + " b=" + true + " p=" + point(1, 2.5))
                log(1 + 2 + "x" + (1 + 2))
                log("quote \\" backslash \\\\ done")
                """)).containsExactly("16.0", "16.25 0.30000000000000004", "n=42 b=true p=(1.0, 2.5, 0.0)", "3x3",
                "quote \" backslash \\ done");
    }

    @Test
    void intDivisionTruncatesAndMixedArithmeticWidens() {
        assertThat(log("", """
                log("" + 7 / 2 + " " + -7 / 2 + " " + 7 % 3 + " " + -7 % 3)
                log("" + 7.0 / 2 + " " + 7 / 2.0 + " " + (1 + 0.5))
                x: Float = 3
                x /= 2
                n: Int = 9
                n /= 2
                log("" + x + " " + n)
                """)).containsExactly("3 -3 1 -1", "3.5 3.5 1.5", "1.5 4");
    }

    @Test
    void listsAndPositionsAreValues() {
        assertThat(log("""
                fun grow(xs: Int[]): Int
                    xs.add(99)
                    return xs.size()
                end
                """, """
                a: Int[]
                a.add(1)
                b: Int[] = a
                b.add(2)
                log(a.size() + " " + b.size() + " " + grow(a) + " " + a.size())
                p: ItemPosition = point(1, 2)
                q: ItemPosition = p
                q.x = 5
                log("" + p.x + " " + q.x)
                ps: ItemPosition[]
                ps.add(p)
                ps[0].y += 10
                log("" + ps[0] + " " + p)
                """)).containsExactly("1 2 2 1", "1.0 5.0", "(1.0, 12.0, 0.0) (1.0, 2.0, 0.0)");
    }

    @Test
    void aListsSizeIsAnIntWhereverItIsStored() {
        assertThat(log("", """
                xs: Int[]
                xs.add(5)
                xs.add(- xs.size())
                xs.add(xs.size() + xs.size())
                xs[0] = - xs.size()
                xs[1] *= xs.size()
                m: Int = xs.size() * 2
                log("" + xs + " " + m)
                """)).containsExactly("[-3, -3, 4] 6");
    }

    @Test
    void loopsAndFunctions() {
        assertThat(log("""
                fun fib(n: Int): Int
                    if n < 2 then return n
                    return fib(n - 1) + fib(n - 2)
                end
                """, """
                sum: Int = 0
                top: Int = 4
                for i = 1 to top
                    sum += i
                    top = 100
                end
                xs: Int[]
                while xs.size() < 3
                    xs.add(xs.size() * 10)
                end
                total: Int = 0
                foreach x in xs
                    total = total + x
                    if x == 10 then xs.add(5)
                end
                log(sum + " " + fib(10) + " " + total + " " + xs.size())
                for i = 3 to 1
                    log("never")
                end
                """)).containsExactly("10 55 30 4");
    }

    @Test
    void conditionalsInBothForms() {
        assertThat(log("""
                phase: enum{start, walk, rest} = walk
                """, """
                x: Int = 5
                if x > 3 then log("big"); log("still big") else log("small")
                if x > 10 then
                    log("huge")
                elseif x > 4 then
                    log("medium " + phase)
                else
                    log("tiny")
                end
                if not (x == 5) or x != 5 then log("no") else log("yes")
                """)).containsExactly("big", "still big", "medium walk", "yes");
    }

    @Test
    void sharedVariablesAreWrittenThroughTheStore() {
        Robots.Robot robot = runOnce("""
                pid: Int = getId()
                sharedsw pos[pid]: ItemPosition
                sharedsw trail[pid]: Int[]
                sharedmw names: String[]
                sharedmw count: Int = 5
                """, """
                pos[pid] = point(3, 4)
                pos[pid].z = 1
                trail[pid].add(7)
                trail[pid][0] += 1
                names.add("a")
                count++
                count += 2
                log("" + pos + " " + trail[pid] + " " + names + " " + count)
                """, 2);
        assertThat(robot.executor.stopReason()).isNull();
        assertThat(robot.log).containsExactly("[(3.0, 4.0, 1.0), (0.0, 0.0, 0.0)] [8] [a] 8");
        // Robot 1 ran the same effect after robot 0's update reached it: sharedmw writes add up.
        assertThat(robot.shared.view()).containsEntry("count", 11L).containsEntry("names", List.of("a", "a"))
                .containsEntry("trail[0]", List.of(8L)).containsEntry("trail[1]", List.of(8L));
    }

    @Test
    void runTimeErrorsStopTheProgramWithAStarlMessage() {
        Robots.Robot outOfRange = runOnce("", "xs: Int[]\nlog(\"\" + xs[3])", 1);
        assertThat(outOfRange.executor.isStopped()).isTrue();
        assertThat(outOfRange.executor.stopReason()).contains("block 'once'")
                .contains("index 3 is out of range for xs (size 0)");

        Robots.Robot zero = runOnce("", "z: Int = 0\nlog(\"\" + 1 / z)", 1);
        assertThat(zero.executor.stopReason()).contains("integer division by zero");

        Robots.Robot foreign = runOnce("pid: Int = getId()\nsharedsw pos[pid]: ItemPosition",
                "pos[(pid + 1) % numBots()] = point(1, 1)", 2);
        assertThat(foreign.executor.stopReason()).contains("robot 0 cannot write pos[1]");
        assertThat(foreign.shared.view()).containsEntry("pos[1]", org.starl.runtime.geom.ItemPosition.ORIGIN);
    }
}
