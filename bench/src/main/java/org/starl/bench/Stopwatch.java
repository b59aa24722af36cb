package org.starl.bench;

import org.starl.runtime.time.WallClock;

/** Elapsed wall time for benchmarks, read through the one class allowed to read it. */
final class Stopwatch {
    private final long startNanos = WallClock.monotonicNanos();

    static Stopwatch start() {
        return new Stopwatch();
    }

    long elapsedNanos() {
        return WallClock.monotonicNanos() - startNanos;
    }

    double elapsedSeconds() {
        return elapsedNanos() / 1e9;
    }
}
