package org.starl.bench;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.starl.lang.CompilationResult;
import org.starl.lang.StarlCompiler;
import org.starl.lang.diag.SourceFile;

/**
 * Every stage of the StarL compiler, javac and the jar included, on programs far past what
 * one Java method or class may hold (the generator splits them): 10,000 blocks, one effect
 * of 10,000 statements, 10,000 variables. The first compile in the JVM is reported apart
 * (it is what {@code starl compile} pays: javac itself is still being compiled by the JIT);
 * the others are the median of a few warm runs.
 */
public final class LargeProgramBenchmark implements Benchmark {
    private static final int SIZE = 10_000;
    private static final int WARM_RUNS = 3;

    @Override
    public String name() {
        return "compiler-large";
    }

    @Override
    public String description() {
        return "StarL compiler, all stages with javac, on 10,000 blocks / a 10,000-statement effect / 10,000 variables";
    }

    @Override
    public List<Figure> run() {
        StarlCompiler compiler = new StarlCompiler();
        List<Figure> figures = new ArrayList<>();
        boolean first = true;
        for (String[] program : List.of(
                new String[] {"10,000 blocks", blocks(SIZE)},
                new String[] {"an effect of 10,000 statements", longEffect(SIZE)},
                new String[] {"10,000 variables", variables(SIZE)})) {
            SourceFile source = new SourceFile("large.starl", program[1]);
            if (first) {
                figures.add(new Figure("first compile in a fresh JVM, " + program[0], compileMs(compiler, source), "ms"));
                first = false;
            }
            double[] runs = new double[WARM_RUNS];
            for (int i = 0; i < WARM_RUNS; i++) {
                runs[i] = compileMs(compiler, source);
            }
            Arrays.sort(runs);
            figures.add(new Figure("compile, warm, " + program[0], runs[WARM_RUNS / 2], "ms"));
        }
        return figures;
    }

    private static double compileMs(StarlCompiler compiler, SourceFile source) {
        Stopwatch watch = Stopwatch.start();
        CompilationResult result = compiler.compile(source, diagnostic -> { });
        double ms = watch.elapsedNanos() / 1e6;
        if (!result.succeeded() || result.jar().isEmpty()) {
            throw new IllegalStateException("the benchmark program does not compile: " + result.errors());
        }
        return ms;
    }

    /** Blocks {@code b0} .. that fire in turn. */
    static String blocks(int count) {
        StringBuilder text = new StringBuilder("x: Int = 0\n");
        for (int i = 0; i < count; i++) {
            text.append("\nb").append(i).append("()\n    pre x == ").append(i).append("\n    eff x = x + 1\n");
        }
        return text.toString();
    }

    /** One block whose effect adds 1 .. {@code count} to {@code x}, a statement each. */
    static String longEffect(int count) {
        StringBuilder text = new StringBuilder("x: Int = 0\n\nadd()\n    pre x == 0\n    eff x = 0\n");
        for (int i = 1; i <= count; i++) {
            text.append("        x = x + ").append(i).append('\n');
        }
        return text.toString();
    }

    /** {@code count} variables, each initialised from the one before. */
    static String variables(int count) {
        StringBuilder text = new StringBuilder("v0: Int = 0\n");
        for (int i = 1; i < count; i++) {
            text.append('v').append(i).append(": Int = v").append(i - 1).append(" + 1\n");
        }
        return text.append("\nb()\n    pre v0 == 0\n    eff v0 = v").append(count - 1).append('\n').toString();
    }
}
