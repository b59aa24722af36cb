package org.starl.bench;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.check.Trace;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioException;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.trace.TraceFormatException;

/**
 * Runs the wall tour as the product does: {@code tour.starl} compiled from the benchmark jar,
 * a scenario file loaded by {@link ScenarioLoader}, the simulator writing a trace file, and that
 * trace read back, so the legs are measured from what any trace tool would see.
 */
final class WallTourRun {
    private static final String APP = "tour.starl";

    private final Path dir;
    /** One loader for every run, so the app is compiled once. */
    private final AppLoader apps = new AppLoader(new StarlSources());

    /** Works in {@code dir}, where it puts the app, the scenarios and the traces. */
    WallTourRun(Path dir) {
        this.dir = dir;
        BundledApps.copy(APP, dir);
    }

    /** The legs of one run of {@code platform}'s tour with {@code seed}. */
    List<WallTourLegs.Leg> legs(Platform platform, long seed) {
        Trace trace = trace(platform, seed);
        return WallTourLegs.of(trace.robots().get(0), WallTourScenario.tour(platform.defaults()));
    }

    /** Runs {@code platform}'s tour with {@code seed} and reads back its trace. */
    Trace trace(Platform platform, long seed) {
        try {
            Path file = dir.resolve("wall-tour-" + platform.name() + ".json");
            Files.writeString(file, WallTourScenario.json(platform, APP));
            Scenario scenario = new ScenarioLoader().load(file);
            apps.load(scenario.robots().get(0).app());
            Path traceFile = dir.resolve("wall-tour-" + platform.name() + "-" + seed + ".jsonl");
            try (BufferedWriter out = Files.newBufferedWriter(traceFile, StandardCharsets.UTF_8);
                 TraceWriter writer = new TraceWriter(out)) {
                new Simulation(scenario, apps.loaded(), seed, WallTourScenario.UNTIL_S, writer, null).run();
            }
            Trace trace = Trace.read(traceFile);
            // Twenty traces per platform would fill the temporary directory for nothing.
            Files.delete(traceFile);
            return trace;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (ScenarioException | AppException | TraceFormatException e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }
}
