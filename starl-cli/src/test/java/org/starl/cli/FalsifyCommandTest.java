package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code starl falsify} as a user runs it: the wall tour against a deadline it misses from some
 * starts; the counterexample it writes reproduces its trace through {@code starl sim}, byte for
 * byte; the files are the same on one job as on three; and its exit codes.
 */
class FalsifyCommandTest {
    private static final Path REPOSITORY = Path.of("..").toAbsolutePath().normalize();

    @TempDir
    Path dir;

    private Path scenario;
    private Path search;

    @BeforeEach
    void copyTheTourAndItsSearch() throws Exception {
        Path app = dir.resolve("apps/reach-avoid-tour/tour.starl");
        Files.createDirectories(app.getParent());
        Files.copy(REPOSITORY.resolve("apps/reach-avoid-tour/tour.starl"), app);
        Path examples = Files.createDirectories(dir.resolve("examples/falsify"));
        scenario = Files.writeString(dir.resolve("examples/wall-tour.json"),
                Files.readString(REPOSITORY.resolve("examples/wall-tour.json")).replace("\"until\": 120.0", "\"until\": 45"));
        search = Files.writeString(examples.resolve("wall-tour-deadline.search.json"),
                Files.readString(REPOSITORY.resolve("examples/falsify/wall-tour-deadline.search.json")));
    }

    @Test
    void aCounterexampleExitsOneAndItsScenarioReproducesItsTraceThroughSim() throws Exception {
        Path out = dir.resolve("out/falsify");
        CliRun run = CliRun.of("falsify", scenario.toString(), "--search", search.toString(), "-o", out.toString(),
                "--budget", "12", "--jobs", "2");
        assertThat(run.exitCode()).as(run.err()).isEqualTo(1);
        assertThat(run.out()).contains("falsify wall-tour.json: 12 runs (cmaes, 1 search, seed 1)")
                .contains("objective: the least of goalSlack, variable:leg (below 0: a counterexample)")
                .containsPattern("best objective: -\\d+\\.\\d{3} at run \\d+")
                .containsPattern("first counterexample: run \\d+")
                .contains("  goalSlack = -").contains("  variable:leg = ")
                .contains("reproduce: starl sim " + out.resolve("counterexample.json"));
        assertThat(run.err()).contains("falsify: 12/12 runs");
        assertThat(out.resolve("runs.csv")).isRegularFile();
        assertThat(Files.readAllLines(out.resolve("runs.csv"))).hasSize(13);
        assertThat(out.resolve("progress.png")).isRegularFile();
        assertThat(out.resolve("figures/trajectories.png")).isRegularFile();
        // The scenario names its program from its own directory.
        assertThat(Files.readString(out.resolve("counterexample.json")))
                .contains("\"app\" : \"../../apps/reach-avoid-tour/tour.starl\"");
        Path again = dir.resolve("again.jsonl");
        CliRun sim = CliRun.of("sim", out.resolve("counterexample.json").toString(), "--trace", again.toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(Files.mismatch(again, out.resolve("counterexample.jsonl"))).isEqualTo(-1);
        CliRun check = CliRun.of("check", again.toString(), "--deadline", "35");
        assertThat(check.out()).containsPattern("goalSlack +-");
    }

    @Test
    void oneJobAndThreeWriteTheSameRunsAndCounterexample() throws Exception {
        Path one = dir.resolve("one");
        Path three = dir.resolve("three");
        CliRun a = CliRun.of("falsify", scenario.toString(), "--search", search.toString(), "-o", one.toString(),
                "--budget", "8", "--jobs", "1", "--method", "random", "--seed", "5");
        CliRun b = CliRun.of("falsify", scenario.toString(), "--search", search.toString(), "-o", three.toString(),
                "--budget", "8", "--jobs", "3", "--method", "random", "--seed", "5");
        assertThat(a.exitCode()).as(a.err()).isIn(0, 1);
        assertThat(b.exitCode()).isEqualTo(a.exitCode());
        assertThat(a.out()).contains("8 runs (random, seed 5)");
        assertThat(Files.readString(three.resolve("runs.csv"))).isEqualTo(Files.readString(one.resolve("runs.csv")));
        assertThat(Files.readString(three.resolve("counterexample.json")))
                .isEqualTo(Files.readString(one.resolve("counterexample.json")));
        assertThat(Files.mismatch(three.resolve("counterexample.jsonl"), one.resolve("counterexample.jsonl")))
                .isEqualTo(-1);
        CliRun other = CliRun.of("falsify", scenario.toString(), "--search", search.toString(), "-o",
                dir.resolve("other").toString(), "--budget", "8", "--method", "random", "--seed", "6");
        assertThat(other.exitCode()).as(other.err()).isIn(0, 1);
        assertThat(Files.readString(dir.resolve("other/runs.csv"))).isNotEqualTo(Files.readString(one.resolve("runs.csv")));
    }

    @Test
    void noCounterexampleWithinTheBudgetExitsZero() throws Exception {
        Path easy = Files.writeString(dir.resolve("examples/falsify/easy.json"), """
                {"parameters": {"robots[0].start[0]": [300, 2000]}, "objective": "goalSlack", "deadlineS": 44,
                 "budget": 3, "searches": 1}""");
        CliRun run = CliRun.of("falsify", scenario.toString(), "--search", easy.toString(), "-o",
                dir.resolve("easy").toString());
        assertThat(run.exitCode()).as(run.err()).isZero();
        assertThat(run.out()).contains("first counterexample: none within the budget");
        assertThat(dir.resolve("easy/counterexample.json")).isRegularFile();
    }

    @Test
    void exitCodes() throws Exception {
        String out = dir.resolve("x").toString();
        CliRun budget = CliRun.of("falsify", scenario.toString(), "--search", search.toString(), "-o", out,
                "--budget", "0");
        assertThat(budget.exitCode()).isEqualTo(64);
        assertThat(budget.err()).isEqualTo("starl falsify: --budget must be from 1 to 100,000 runs, not 0\n");
        assertThat(CliRun.of("falsify", scenario.toString(), "--search", search.toString(), "-o", out, "--method",
                "annealing").exitCode()).isEqualTo(64);
        assertThat(CliRun.of("falsify", scenario.toString(), "--search", search.toString()).exitCode()).isEqualTo(64);

        Path bad = Files.writeString(dir.resolve("bad.json"), "{\"parameters\": {\"environment.windMps\": [0, 8]},\n"
                + " \"objective\": \"clearance\"}");
        CliRun badSearch = CliRun.of("falsify", scenario.toString(), "--search", bad.toString(), "-o", out);
        assertThat(badSearch.exitCode()).isEqualTo(65);
        assertThat(badSearch.err()).contains(bad + ":2:15: objective: no robustness value \"clearance\"; known: ")
                .doesNotContain("Exception").doesNotContain("\tat ");

        CliRun noScenario = CliRun.of("falsify", dir.resolve("nope.json").toString(), "--search", search.toString(),
                "-o", out);
        assertThat(noScenario.exitCode()).isEqualTo(66);
        assertThat(noScenario.err()).isEqualTo("starl falsify: " + dir.resolve("nope.json") + ": no such file\n");
        CliRun noSearch = CliRun.of("falsify", scenario.toString(), "--search", dir.resolve("nope.json").toString(),
                "-o", out);
        assertThat(noSearch.exitCode()).isEqualTo(66);
        assertThat(noSearch.err()).isEqualTo("starl falsify: --search " + dir.resolve("nope.json") + ": no such file\n");

        Path file = Files.writeString(dir.resolve("a-file"), "");
        CliRun blocked = CliRun.of("falsify", scenario.toString(), "--search", search.toString(), "-o",
                file.resolve("out").toString(), "--budget", "1");
        assertThat(blocked.exitCode()).isEqualTo(73);
        assertThat(blocked.err()).contains("starl falsify: cannot create " + file.resolve("out"));
        assertThat(dir.resolve("x")).doesNotExist();
    }
}
