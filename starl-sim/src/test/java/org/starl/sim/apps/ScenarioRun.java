package org.starl.sim.apps;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

/**
 * A scenario file run in-process as {@code starl sim --trace} runs it: every app it names
 * compiled, the trace written beside the file, and D1–A1 checked on that trace.
 */
final class ScenarioRun {
    private ScenarioRun() {
    }

    /** What the run did and wrote. */
    record Outcome(Simulation.Result result, Path trace, List<String> lines) {
    }

    /** Runs {@code file} with {@code seed} up to {@code untilS}, telling {@code observer} (or nobody) after each slice. */
    static Outcome run(Path file, long seed, double untilS, Simulation.Observer observer) throws Exception {
        Scenario scenario = new ScenarioLoader().load(file);
        AppLoader apps = new AppLoader(new StarlSources());
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.load(robot.app());
        }
        Path trace = file.resolveSibling(file.getFileName().toString().replaceFirst("\\.json$", "") + ".jsonl");
        Simulation.Result result;
        try (BufferedWriter out = Files.newBufferedWriter(trace, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            result = new Simulation(scenario, apps.loaded(), seed, untilS, writer, observer).run();
        }
        TraceAssertions.assertSemantics(trace);
        return new Outcome(result, trace, Files.readAllLines(trace));
    }
}
