package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;

/**
 * A scenario the simulator benchmarks write and run, timing the run alone: loading it,
 * compiling its app and setting up its robots (a while, for 10,000) are not simulation.
 */
final class TimedScenario {
    /** What a timed run did, how long it took, and the most heap it used (set-up included), in MB. */
    record Outcome(Simulation.Result result, double wallS, double peakHeapMb) {
        /** Simulated seconds per wall-clock second. */
        double speed() {
            return result.endS() / wallS;
        }

        /** {@code doReachAvoid} calls done, over all robots. */
        long callsDone() {
            return result.robots().stream().mapToLong(robot -> robot.done()).sum();
        }

    }

    /**
     * How a timed run uses threads: always {@code count} of them, or ({@code chosen}) one or
     * {@code count}, as the run finds faster ({@code starl sim}'s default).
     */
    record Threads(int count, boolean chosen) {
        /** Always {@code count} threads. */
        static Threads fixed(int count) {
            return new Threads(count, false);
        }

        /** One thread or {@code count}, as the run finds faster. */
        static Threads chosen(int count) {
            return new Threads(count, true);
        }

        /** A figure's label for a run of {@code what} this way. */
        String label(String what) {
            return what + ", " + (chosen ? "1 or " : "") + count + (count == 1 ? " thread" : " threads")
                    + (chosen ? ", chosen" : "");
        }

        void apply(Simulation simulation) {
            if (chosen) {
                simulation.useThreadsAsFast(count);
            } else {
                simulation.useThreads(count);
            }
        }
    }

    private TimedScenario() {
    }

    /** A new temporary folder holding the bundled app {@code app}, for the scenarios that run it. */
    static Path folderWith(String app, String prefix) {
        try {
            Path dir = Files.createTempDirectory(prefix);
            BundledApps.copy(app, dir);
            return dir;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Writes {@code json} to {@code file} and runs it to {@code untilS} on {@code threads}. The
     * heap's peak is counted from when the app is compiled, after a collection, before the
     * robots are set up.
     */
    static Outcome run(Path file, String json, double untilS, Threads threads) {
        try {
            Files.writeString(file, json);
            Scenario scenario = new ScenarioLoader().load(file);
            AppLoader apps = new AppLoader(new StarlSources());
            apps.load(scenario.robots().get(0).app());
            System.gc();
            resetPeaks();
            Simulation simulation = new Simulation(scenario, apps.loaded(), scenario.seed(), untilS, null, null);
            threads.apply(simulation);
            Stopwatch stopwatch = Stopwatch.start();
            Simulation.Result result = simulation.run();
            double wallS = stopwatch.elapsedSeconds();
            return new Outcome(result, wallS, peakHeapBytes() / 1e6);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (ScenarioException | AppException e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }

    private static void resetPeaks() {
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                pool.resetPeakUsage();
            }
        }
    }

    private static long peakHeapBytes() {
        long peak = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                peak += pool.getPeakUsage().getUsed();
            }
        }
        return peak;
    }
}
