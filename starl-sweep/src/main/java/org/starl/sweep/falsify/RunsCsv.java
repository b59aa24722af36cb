package org.starl.sweep.falsify;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.starl.sim.check.Robustness;
import org.starl.sim.check.RobustnessValue;

/**
 * {@code runs.csv}: one row per run in run-number order — the run, its search, each parameter's
 * value (the column named by its key path), the objective, each robustness value, and why the
 * point was refused if it was. Numbers as {@link Numbers#plain}: {@code inf} for a vacuous value,
 * empty for none.
 */
final class RunsCsv {
    /** The file's name in the output directory. */
    static final String FILE = "runs.csv";

    private RunsCsv() {
    }

    /** The header's columns for {@code search}. */
    static List<String> columns(Search search) {
        List<String> columns = new ArrayList<>(List.of("run", "search"));
        for (Parameter parameter : search.parameters()) {
            columns.add(parameter.path().text());
        }
        columns.add("objective");
        columns.addAll(Robustness.names(search.goal()));
        columns.add("refused");
        return columns;
    }

    static void write(Search search, List<FalsifyRun> runs, Path file) throws IOException {
        List<String> names = Robustness.names(search.goal());
        try (BufferedWriter out = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            out.write(line(columns(search)));
            for (FalsifyRun run : runs) {
                List<String> cells = new ArrayList<>();
                cells.add(Integer.toString(run.run()));
                cells.add(Integer.toString(run.search()));
                for (double value : run.values()) {
                    cells.add(Numbers.plain(value));
                }
                cells.add(Numbers.plain(run.objective()));
                for (String name : names) {
                    Optional<RobustnessValue> value = run.report() == null ? Optional.empty() : run.report().find(name);
                    cells.add(value.map(v -> Numbers.plain(v.value())).orElse(""));
                }
                cells.add(run.refused() == null ? "" : run.refused());
                out.write(line(cells));
            }
        }
    }

    private static String line(List<String> cells) {
        StringBuilder line = new StringBuilder();
        for (String cell : cells) {
            if (line.length() > 0) {
                line.append(',');
            }
            line.append(quoted(cell));
        }
        return line.append('\n').toString();
    }

    /** A cell as RFC 4180 has it: in double quotes, its own doubled, if it holds a comma, a quote or a line break. */
    static String quoted(String cell) {
        if (cell.indexOf(',') < 0 && cell.indexOf('"') < 0 && cell.indexOf('\n') < 0 && cell.indexOf('\r') < 0) {
            return cell;
        }
        return '"' + cell.replace("\"", "\"\"") + '"';
    }
}
