package org.starl.bench;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.ServiceLoader;

/** The benchmarks on the class path, by name. */
public final class Benchmarks {
    private Benchmarks() {
    }

    /** Every benchmark found, sorted by name. */
    public static List<Benchmark> all() {
        List<Benchmark> found = new ArrayList<>();
        for (Benchmark benchmark : ServiceLoader.load(Benchmark.class, Benchmarks.class.getClassLoader())) {
            found.add(benchmark);
        }
        found.sort(Comparator.comparing(Benchmark::name));
        return found;
    }
}
