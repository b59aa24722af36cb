package org.starl.sweep.falsify;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.TextNode;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.starl.sim.check.RobustnessReport;
import org.starl.sim.plot.TracePlots;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.trace.TraceFormatException;

/**
 * What a search leaves in its directory (docs/falsify.md): {@code runs.csv}, {@code progress.png}
 * and, if any run ran, the worst run as {@code counterexample.json} (a scenario {@code starl sim}
 * runs as it is, its programs named from the directory), its trace {@code counterexample.jsonl}
 * and its figures in {@code figures/}. The trace is made by running {@code counterexample.json}
 * itself, so it is the trace {@code starl sim DIR/counterexample.json --trace ...} writes.
 */
public final class FalsifyOutput {
    /** The worst run's scenario. */
    public static final String COUNTEREXAMPLE = "counterexample.json";
    /** The worst run's trace. */
    public static final String COUNTEREXAMPLE_TRACE = "counterexample.jsonl";
    /** The worst run's figures, as {@code starl plot} writes them. */
    public static final String FIGURES = "figures";
    /** Every run. */
    public static final String RUNS = RunsCsv.FILE;
    /** The objective against the runs. */
    public static final String PROGRESS = ProgressFigure.FILE;

    /**
     * What was written.
     *
     * @param counterexample the worst run's scenario, or null if no run ran
     * @param trace          its trace, or null
     * @param figures        its figures
     * @param reproduced     the robustness values of its trace, or null
     */
    public record Written(Path counterexample, Path trace, List<Path> figures, Path runs, Path progress,
                         RobustnessReport reproduced) {
        public Written {
            figures = List.copyOf(figures);
        }
    }

    private FalsifyOutput() {
    }

    /**
     * Writes {@code result} into {@code dir} (made if missing; files of the same names replaced).
     *
     * @throws IOException           if a file cannot be written
     * @throws IllegalStateException if the worst run, run again from its file, does not give its value again (a bug)
     */
    public static Written write(Falsifier falsifier, Falsifier.Result result, Path dir) throws IOException {
        Files.createDirectories(dir);
        Path runs = dir.resolve(RUNS);
        RunsCsv.write(result.search(), result.runs(), runs);
        Path progress = dir.resolve(PROGRESS);
        ProgressFigure.write(result.search(), result.runs(), progress);
        FalsifyRun worst = result.worst();
        if (worst == null) {
            return new Written(null, null, List.of(), runs, progress, null);
        }
        Path scenario = dir.resolve(COUNTEREXAMPLE);
        ObjectNode tree = runnableFrom(falsifier.scenarioOf(worst), result.search().scenarioFile(), dir);
        Files.writeString(scenario, tree.toPrettyString() + "\n", StandardCharsets.UTF_8);
        Path trace = dir.resolve(COUNTEREXAMPLE_TRACE);
        RobustnessReport reproduced;
        try {
            reproduced = falsifier.reproduce(scenario, trace);
        } catch (SearchException e) {
            throw new IllegalStateException("the counterexample's own scenario is refused: " + e.getMessage(), e);
        }
        double again = falsifier.objective(reproduced);
        if (Double.compare(again, worst.objective()) != 0) {
            throw new IllegalStateException("run " + worst.run() + " gave the objective " + worst.objective()
                    + ", its scenario file " + again + ": a run is not deterministic");
        }
        List<Path> figures;
        try {
            figures = TracePlots.writeAll(RecordedRun.read(trace), dir.resolve(FIGURES));
        } catch (TraceFormatException e) {
            throw new IllegalStateException("the counterexample's own trace cannot be read: " + e.getMessage(), e);
        }
        return new Written(scenario, trace, figures, runs, progress, reproduced);
    }

    /**
     * {@code tree}, a scenario of {@code scenarioFile}, with its program paths ({@code app} and
     * each {@code robots[].app}) made to name the same files from {@code dir}: relative to it.
     */
    static ObjectNode runnableFrom(ObjectNode tree, Path scenarioFile, Path dir) {
        Path from = scenarioFile.toAbsolutePath().getParent();
        Path to = dir.toAbsolutePath().normalize();
        List<ObjectNode> holders = new ArrayList<>();
        holders.add(tree);
        JsonNode robots = tree.get("robots");
        if (robots != null && robots.isArray()) {
            for (JsonNode robot : robots) {
                if (robot instanceof ObjectNode object) {
                    holders.add(object);
                }
            }
        }
        for (ObjectNode holder : holders) {
            JsonNode app = holder.get("app");
            if (app != null && app.isTextual()) {
                Path program = from.resolve(app.textValue()).normalize();
                holder.set("app", TextNode.valueOf(named(program, to)));
            }
        }
        return tree;
    }

    /**
     * {@code program} as {@code dir} names it: relative to it if the two share a directory below
     * the file system's root (a repository's program from an output directory in it), else its
     * absolute path, which works from anywhere.
     */
    static String named(Path program, Path dir) {
        boolean shared = program.getRoot() != null && program.getRoot().equals(dir.getRoot())
                && program.getNameCount() > 1 && dir.getNameCount() > 0
                && program.getName(0).equals(dir.getName(0));
        return shared ? dir.relativize(program).toString().replace('\\', '/') : program.toString();
    }
}
