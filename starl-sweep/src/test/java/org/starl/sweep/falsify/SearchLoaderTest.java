package org.starl.sweep.falsify;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sim.check.RobustnessGoal;
import org.starl.sweep.SweepFixture;

/** Search files: what a good one gives, and how a bad one is refused at its line and column, before any run. */
class SearchLoaderTest {
    @TempDir
    Path dir;

    private SweepFixture fixture;

    @BeforeEach
    void copyTheTour() throws Exception {
        fixture = SweepFixture.wallTour(dir, 60);
    }

    private Search load(String json) throws Exception {
        return new SearchLoader().load(fixture.file("s.json", json), fixture.scenario());
    }

    private String refused(String json) throws Exception {
        Path file = fixture.file("s.json", json);
        try {
            new SearchLoader().load(file, fixture.scenario());
        } catch (SearchException e) {
            return e.getMessage().replace(file.toString(), "s.json").replace(fixture.scenario().toString(),
                    "wall-tour.json");
        }
        throw new AssertionError("accepted: " + json);
    }

    @Test
    void aGoodFileGivesItsBoxObjectiveAndDefaults() throws Exception {
        Search search = load("""
                {"parameters": {"environment.windMps": [0, 8], "robots[0].start[0]": [500, 2000]},
                 "objective": ["goalSlack", "variable:leg"], "deadlineS": 60, "want": {"leg": 4}}""");
        assertThat(search.parameters()).extracting(p -> p.path().text())
                .containsExactly("environment.windMps", "robots[0].start[0]");
        assertThat(search.parameters().get(1).low()).isEqualTo(500);
        assertThat(search.parameters().get(1).high()).isEqualTo(2000);
        assertThat(search.objective()).containsExactly("goalSlack", "variable:leg");
        assertThat(search.goal()).isEqualTo(new RobustnessGoal(60.0, java.util.Map.of("leg", 4.0)));
        assertThat(search.method()).isEqualTo(Method.cmaes);
        assertThat(search.budget()).isEqualTo(SearchLoader.DEFAULT_BUDGET);
        assertThat(search.searches()).isEqualTo(SearchLoader.DEFAULT_SEARCHES);
        assertThat(search.seed()).isEqualTo(SearchLoader.DEFAULT_SEED);
        assertThat(search.stopAtFirst()).isFalse();
        // The box's values land where the key paths say, and the wanted variable is recorded.
        String json = Candidates.scenario(search.scenario(), search.parameters(), new double[] {2.5, 1500},
                java.util.List.of("leg")).toString();
        assertThat(json).contains("\"windMps\":2.5").contains("\"start\":[1500.0,500,0]").contains("\"record\":[\"leg\"]");
    }

    @Test
    void theFileIsReadStrictly() throws Exception {
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]},
                 "objective": "unsafeClearance", "budgett": 10}""")).isEqualTo(
                "s.json:2:34: unknown key 'budgett'; known keys here: budget, deadlineS, method, objective, "
                        + "parameters, searches, seed, stopAtFirst, want");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]},
                 "objective": "unsafeClearance", "budget": 10, "budget": 20}""")).startsWith(
                "s.json:2:56: invalid JSON: the key 'budget' is given twice in one object");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]},
                 "objective": "unsafeClearance", "budget": "ten"}""")).isEqualTo(
                "s.json:2:44: budget: expected an integer, found \"ten\"");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]},
                 "objective": "unsafeClearance", "seed": null}""")).isEqualTo(
                "s.json:2:42: seed: null is not a value here; leave the key out for its default");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 1e999]},
                 "objective": "unsafeClearance"}""")).isEqualTo(
                "s.json:1:44: parameters.environment.windMps[1]: a finite number, not Infinity");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": "unsafeClearance"} {}""")).startsWith(
                "s.json:1:81: invalid JSON: ");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": "unsafeClearance", "budget": 100001}"""))
                .isEqualTo("s.json:1:91: budget: from 1 to 100,000, not 100001");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": "unsafeClearance", "method": "annealing"}"""))
                .isEqualTo("s.json:1:91: method: \"cmaes\" or \"random\", not \"annealing\"");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [8, 0]}, "objective": "unsafeClearance"}""")).isEqualTo(
                "s.json:1:40: parameters.environment.windMps: the range's low end must be below its high end: [8, 0]");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, null]}, "objective": "unsafeClearance"}""")).isEqualTo(
                "s.json:1:44: parameters.environment.windMps[1]: expected a number, found null");
        assertThat(refused("""
                {"parameters": {}, "objective": "unsafeClearance"}""")).startsWith(
                "s.json:1:16: parameters: an object of key paths, each with its [low, high]");
    }

    @Test
    void theObjectiveNamesRobustnessValuesOfTheGoal() throws Exception {
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": "clearance"}""")).isEqualTo(
                "s.json:1:62: objective: no robustness value \"clearance\"; known: D1, D2, F1, F2, A1, "
                        + "unsafeClearance, unsafeDwell, smallestGap");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": ["D1", "goalSlack"]}""")).isEqualTo(
                "s.json:1:69: objective[1]: no robustness value \"goalSlack\" (goalSlack needs a 'deadlineS'); known: "
                        + "D1, D2, F1, F2, A1, unsafeClearance, unsafeDwell, smallestGap");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": "variable:leg", "deadlineS": 60}"""))
                .isEqualTo("s.json:1:62: objective: no robustness value \"variable:leg\" (a variable:NAME needs NAME in "
                        + "'want'); known: D1, D2, F1, F2, A1, unsafeClearance, unsafeDwell, smallestGap, goalSlack");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": ["D1", "D1"]}""")).isEqualTo(
                "s.json:1:69: objective[1]: 'D1' is named twice");
    }

    @Test
    void theBoxIsCheckedAgainstTheScenarioAtItsCornersAndCentre() throws Exception {
        assertThat(refused("""
                {"parameters": {"robots[1].start[0]": [500, 1000]}, "objective": "D1"}""")).isEqualTo(
                "s.json:1:17: parameters.robots[1].start[0]: in wall-tour.json: robots has 1 entry, so there is no [1]");
        assertThat(refused("""
                {"parameters": {"robots[0].stat": [500, 1000]}, "objective": "D1"}""")).startsWith(
                "s.json:1:17: parameters.robots[0].stat: in wall-tour.json: robots[0]: unknown key 'stat'; known keys here: ");
        assertThat(refused("""
                {"parameters": {"environment.windMps": [0, 80]}, "objective": "D1"}""")).isEqualTo(
                "s.json:1:44: parameters.environment.windMps[1]: in wall-tour.json, its high end 80 is refused: "
                        + "environment.windMps: must be a number of metres per second from 0 to 50, not 80.0");
        // The wall stands from x = 2300 to 2700 up to y = 2000: the box's centre starts the robot inside it.
        assertThat(refused("""
                {"parameters": {"robots[0].start[0]": [500, 4500]}, "objective": "D1"}""")).startsWith(
                "s.json:1:39: parameters.robots[0].start[0]: in wall-tour.json, its centre 2500 is refused: robots[0]");
        assertThat(refused("""
                {"parameters": {"seed": [1, 5]}, "objective": "D1"}""")).isEqualTo(
                "s.json:1:17: parameters.seed: 'seed' is not a number to search: the runs keep the scenario's seed");
    }

    @Test
    void aWantedVariableNoProgramHasIsRefusedBeforeAnyRun() throws Exception {
        Search search = load("""
                {"parameters": {"environment.windMps": [0, 8]}, "objective": "variable:legs",
                 "want": {"legs": 4}}""");
        try {
            new Falsifier(search);
            throw new AssertionError("accepted");
        } catch (SearchException e) {
            assertThat(e.getMessage().replace(search.file().toString(), "s.json"))
                    .startsWith("s.json:2:11: want.legs: the trace cannot record it: ").contains("legs").contains("leg");
        }
    }

    @Test
    void aBoxOfMoreThanAHundredParametersIsRefused() throws Exception {
        StringBuilder parameters = new StringBuilder();
        for (int i = 0; i <= SearchLimits.MAX_PARAMETERS; i++) {
            parameters.append(i == 0 ? "" : ", ").append("\"world.obstacles[0].max[").append(i).append("]\": [0, 1]");
        }
        assertThat(refused("{\"parameters\": {" + parameters + "}, \"objective\": \"D1\"}")).isEqualTo(
                "s.json:1:16: parameters: 101 parameters; at most 100");
    }

    @Test
    void aSearchFileBeyondItsSizeIsRefusedUnread() throws Exception {
        Path file = fixture.file("big.json", "{\"parameters\": {}, \"x\": \"" + "a".repeat(1024 * 1024) + "\"}");
        try {
            new SearchLoader().load(file, fixture.scenario());
            throw new AssertionError("accepted");
        } catch (SearchException e) {
            assertThat(e.getMessage()).contains("a search file has at most 1,048,576 (1 MiB)");
        }
        assertThat(Files.size(file)).isGreaterThan(SearchLimits.MAX_FILE_BYTES);
    }
}
