package org.starl.sim.apps;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.starl.sim.check.TraceAssertions;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.runtime.trace.TraceWriter;

/**
 * {@code "stopWhen": "allDone"} with programs that wait on the group: a robot waiting for the
 * leader, a decision, a barrier or a lock has no enabled block, yet the run is not over until
 * it has what it waits for; once all is quiet the run ends within a second.
 */
class AllDoneCoordinationTest {
    private static final Path RESOURCES = Path.of("src", "test", "resources", "quiet").toAbsolutePath();
    private static final Path CONSENSUS = RESOURCES.resolve("propose-decide.starl");
    private static final Path BARRIERS = RESOURCES.resolve("barrier-rounds.starl");
    private static final Path LOCKS = RESOURCES.resolve("lock-turns.starl");
    private static final double UNTIL_S = 60;
    private static final Pattern TIME = Pattern.compile("\"t\":([0-9.]+)");
    private static final Pattern LOG = Pattern.compile("\"robot\":([0-9]+),\"text\":\"([^\"]*)\"");

    @TempDir
    Path dir;

    /** A finished run: how it ended and its trace. */
    private record Run(Simulation.Result result, List<String> lines) {
        /** The texts robot {@code id} logged, in order. */
        List<String> logs(int id) {
            List<String> texts = new ArrayList<>();
            for (String line : lines) {
                if (line.startsWith("{\"ev\":\"log\"")) {
                    Matcher m = LOG.matcher(line);
                    if (m.find() && Integer.parseInt(m.group(1)) == id) {
                        texts.add(m.group(2));
                    }
                }
            }
            return texts;
        }

        /** When the last thing happened that a program or the group could still react to. */
        double lastActivityS() {
            double last = 0;
            for (String line : lines) {
                if (line.startsWith("{\"ev\":\"block\"") || line.startsWith("{\"ev\":\"flags\"")
                        || line.startsWith("{\"ev\":\"shared\"") || line.startsWith("{\"ev\":\"log\"")) {
                    last = Math.max(last, time(line));
                }
            }
            return last;
        }

        String endLine() {
            return lines.get(lines.size() - 1);
        }
    }

    private static double time(String line) {
        Matcher m = TIME.matcher(line);
        return m.find() ? Double.parseDouble(m.group(1)) : -1;
    }

    private Run run(Path app, int robots, long seed, double loss, String faults) throws Exception {
        return run(app, robots, seed, loss, faults, "allDone", UNTIL_S);
    }

    private Run run(Path app, int robots, long seed, double loss, String faults, String stopWhen, double untilS)
            throws Exception {
        List<String> specs = new ArrayList<>();
        for (int id = 0; id < robots; id++) {
            specs.add(String.format(Locale.ROOT, "{\"platform\": \"irobot-create\", \"start\": [%d, 700, 0]}",
                    700 + 1100 * id));
        }
        String json = String.format(Locale.ROOT, """
                {"name": "quiet", "app": "%s", "seed": %d, "until": %s, "stopWhen": "%s",
                 "world": {"max": [%d, 4000, 3000]}, "robots": [%s],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": %s}, "faults": [%s]}""",
                app.toString().replace("\\", "\\\\"), seed, untilS, stopWhen, 1100 * robots + 300,
                String.join(", ", specs), loss, faults);
        Path file = dir.resolve("scenario-" + seed + ".json");
        Files.writeString(file, json);
        ScenarioRun.Outcome run = ScenarioRun.run(file, seed, untilS, null);
        return new Run(run.result(), run.lines());
    }

    /** The run ended by all done, well before {@code until}, and within a second of its last activity. */
    private static void assertEndedQuietly(Run run) {
        assertThat(run.result().reason()).isEqualTo(Simulation.EndReason.ALL_DONE);
        assertThat(run.endLine()).startsWith("{\"ev\":\"end\"").endsWith("\"reason\":\"allDone\"}");
        assertThat(run.result().endS()).isLessThan(UNTIL_S);
        assertThat(run.result().endS() - run.lastActivityS()).as("end after the last activity, s")
                .isGreaterThan(0).isLessThanOrEqualTo(1.0);
    }

    @ParameterizedTest(name = "seed {0}")
    @CsvSource({"1", "2", "3"})
    void setConsensusWithTheLeaderCrashingAtOneSecondEndsOnlyOnceEverySurvivorDecided(long seed) throws Exception {
        Run run = run(CONSENSUS, 6, seed, 0.1, "{\"at\": 1.0, \"kind\": \"crash\", \"robot\": 0}");
        assertEndedQuietly(run);
        assertThat(run.lines()).contains("{\"ev\":\"fault\",\"t\":1,\"kind\":\"crash\",\"robot\":0}");
        // The leader crashed before anyone decided: robot 1 takes over once robot 0 is suspected.
        assertThat(run.result().endS()).isGreaterThan(2.0);
        String decided = null;
        for (int id = 1; id < 6; id++) {
            List<String> logs = run.logs(id);
            assertThat(logs).as("robot %d", id).hasSize(1);
            assertThat(logs.get(0)).as("robot %d", id).matches("decided [0-9]*5");
            if (decided == null) {
                decided = logs.get(0);
            }
            assertThat(logs.get(0)).as("robot %d", id).isEqualTo(decided);
        }
    }

    @Test
    void setConsensusWithoutFaultsEndsWithinASecondOfTheLastDecision() throws Exception {
        Run run = run(CONSENSUS, 4, 4, 0, "");
        assertEndedQuietly(run);
        double lastDecisionS = 0;
        for (String line : run.lines()) {
            if (line.contains("\"text\":\"decided ")) {
                lastDecisionS = Math.max(lastDecisionS, time(line));
            }
        }
        for (int id = 0; id < 4; id++) {
            assertThat(run.logs(id)).as("robot %d", id).singleElement().asString().startsWith("decided ");
        }
        // Nothing happens after the decisions but the programs going idle: the end follows within 1 s.
        assertThat(run.lastActivityS()).isEqualTo(lastDecisionS);
        assertThat(run.result().endS()).isGreaterThan(lastDecisionS).isLessThanOrEqualTo(lastDecisionS + 1.0);
    }

    @Test
    void theCheckOnlyReadsARunStoppedByTimeThereHasTheSameTrace() throws Exception {
        String crash = "{\"at\": 1.0, \"kind\": \"crash\", \"robot\": 0}";
        Run quiet = run(CONSENSUS, 5, 10, 0.2, crash);
        Run timed = run(CONSENSUS, 5, 10, 0.2, crash, "time", quiet.result().endS());
        assertThat(timed.result().reason()).isEqualTo(Simulation.EndReason.UNTIL);
        assertThat(timed.lines().subList(0, timed.lines().size() - 1))
                .isEqualTo(quiet.lines().subList(0, quiet.lines().size() - 1));
        assertThat(timed.endLine()).isEqualTo(quiet.endLine().replace("allDone", "until"));
    }

    @ParameterizedTest(name = "crash {0} (-1: none), seed {1}")
    @CsvSource({"-1, 5", "3, 6", "0, 7"})
    void everyLiveRobotPassesEveryBarrierBeforeTheEnd(int crash, long seed) throws Exception {
        // At 2.5 s every robot is on its first walk; the others then wait at barrier 2 for the crashed one.
        String faults = crash < 0 ? "" : "{\"at\": 2.5, \"kind\": \"crash\", \"robot\": " + crash + "}";
        Run run = run(BARRIERS, 4, seed, 0.1, faults);
        assertEndedQuietly(run);
        for (int id = 0; id < 4; id++) {
            if (id != crash) {
                assertThat(run.logs(id)).as("robot %d", id).containsExactly("round 1", "round 2", "round 3", "round 4");
            }
        }
    }

    @ParameterizedTest(name = "crash {0} (-1: none), seed {1}")
    @CsvSource({"-1, 8", "0, 9"})
    void everyRobotThatWantsTheLockGetsItBeforeTheEnd(int crash, long seed) throws Exception {
        // Robot 0, the first lock manager, crashing at 1 s leaves the lock with no manager for 1 s, then a new
        // manager waits one lease (2 s) before its first grant: the robots wait with no block enabled.
        String faults = crash < 0 ? "" : "{\"at\": 1.0, \"kind\": \"crash\", \"robot\": " + crash + "}";
        Run run = run(LOCKS, 4, seed, 0.1, faults);
        assertEndedQuietly(run);
        int live = crash < 0 ? 4 : 3;
        List<String> turns = new ArrayList<>();
        for (int id = 0; id < 4; id++) {
            if (id != crash) {
                assertThat(run.logs(id)).as("robot %d", id).singleElement().asString()
                        .startsWith("turn of " + id + " after [");
                turns.add(run.logs(id).get(0));
            }
        }
        // One turn at a time: the i-th turn sees the i earlier ones and its own.
        List<Integer> sizes = new ArrayList<>();
        for (String turn : turns) {
            sizes.add(turn.replaceAll(".*\\[|\\].*", "").split(", ").length);
        }
        assertThat(sizes).containsExactlyInAnyOrderElementsOf(rangeClosed(1, live));
    }

    private static List<Integer> rangeClosed(int from, int to) {
        List<Integer> numbers = new ArrayList<>();
        for (int i = from; i <= to; i++) {
            numbers.add(i);
        }
        return numbers;
    }
}
