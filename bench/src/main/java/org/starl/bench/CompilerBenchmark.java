package org.starl.bench;

import java.util.List;
import org.starl.lang.CompilationResult;
import org.starl.lang.StarlCompiler;
import org.starl.lang.diag.SourceFile;

/**
 * Front-end throughput of the StarL compiler: parse, resolve, check and generate Java for a
 * generated program of about 10,000 lines, in a warm JVM (javac and the jar are not timed:
 * they are the JDK's). The reference: the Koord compiler does about 42,000 lines/s
 * for the same stages on the same machine.
 */
public final class CompilerBenchmark implements Benchmark {
    private static final int TARGET_LINES = 10_000;
    private static final double WARM_UP_SECONDS = 4.0;
    private static final double MEASURE_SECONDS = 3.0;

    @Override
    public String name() {
        return "compiler";
    }

    @Override
    public String description() {
        return "StarL front end (parse + resolve + check + generate) on a generated 10,000-line program, warm JVM";
    }

    @Override
    public List<Figure> run() {
        SourceFile source = new SourceFile("bench.starl", program(TARGET_LINES));
        long lines = source.text().lines().count();
        StarlCompiler compiler = new StarlCompiler();
        // The JIT needs a few dozen runs before the front end reaches its steady speed.
        Stopwatch warmUp = Stopwatch.start();
        while (warmUp.elapsedSeconds() < WARM_UP_SECONDS) {
            frontEnd(compiler, source);
        }
        int runs = 0;
        Stopwatch watch = Stopwatch.start();
        do {
            frontEnd(compiler, source);
            runs++;
        } while (watch.elapsedSeconds() < MEASURE_SECONDS);
        double seconds = watch.elapsedSeconds();
        return List.of(
                new Figure("front end throughput", lines * runs / seconds, "lines/s"),
                new Figure("front end, one " + lines + "-line program", seconds / runs * 1000, "ms"));
    }

    private static void frontEnd(StarlCompiler compiler, SourceFile source) {
        CompilationResult result = compiler.generateJava(source, diagnostic -> { });
        if (!result.succeeded()) {
            throw new IllegalStateException("the benchmark program does not compile: " + result.errors());
        }
    }

    /** A program of about {@code lines} lines that uses most of the language. */
    static String program(int lines) {
        StringBuilder text = new StringBuilder(lines * 32);
        text.append("""
                // Generated for the compiler benchmark.
                pid: Int = getId()
                loc: enum{init, run, wait} = init
                counter: Int = 0
                total: Float = 0.0
                route: ItemPosition[]
                sharedsw pos[pid]: ItemPosition
                sharedmw round: Int = 0

                initialize()
                    pre loc == init
                    eff route = getInput(); loc = run

                """);
        int unit = 0;
        while (text.chars().filter(c -> c == '\n').count() < lines) {
            appendUnit(text, unit++);
        }
        return text.toString();
    }

    private static void appendUnit(StringBuilder text, int n) {
        text.append("fun step").append(n).append("(p: ItemPosition[], me: Int, scale: Float): ItemPosition\n")
            .append("    k: Int = (me + ").append(n).append(") % numBots()\n")
            .append("    sum: Float = 0.0\n")
            .append("    for i = 0 to p.size() - 1\n")
            .append("        sum += dist(p[i], p[k]) * scale\n")
            .append("    end\n")
            .append("    foreach q in p\n")
            .append("        if q.x > sum then sum = sum - q.x / 2 else sum += 1\n")
            .append("    end\n")
            .append("    target: ItemPosition = point(sum, sum * 2, 0)\n")
            .append("    target.y = target.y + sqrt(abs(sum)) - min(1.5, scale)\n")
            .append("    if k == me then\n")
            .append("        log(\"robot \" + me + \" at \" + target)\n")
            .append("    elseif k > me then\n")
            .append("        target.x += 1\n")
            .append("    else\n")
            .append("        target.z = 0.0\n")
            .append("    end\n")
            .append("    return target\n")
            .append("end\n\n")
            .append("move").append(n).append("()\n")
            .append("    pre loc == run && counter % ").append(n + 2).append(" == 0 &&\n")
            .append("        (!active || done) && round < ").append(n + 1).append("\n")
            .append("    eff pos[pid] = step").append(n).append("(pos, pid, 1.5)\n")
            .append("        doReachAvoid(pos[pid], getObstacles())\n")
            .append("        counter++; total = total + getTime()\n")
            .append("        while counter > 1000\n")
            .append("            counter -= 1000\n")
            .append("        end\n")
            .append("        round = round + 1\n\n");
    }
}
