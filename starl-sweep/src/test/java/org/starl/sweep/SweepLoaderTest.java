package org.starl.sweep;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Sweep files: how they expand into runs, and how a bad one is refused, at its line, before any run. */
class SweepLoaderTest {
    private static final String GOAL = "\"goal\": {\"ended\": \"allDone\"}";

    @TempDir
    Path dir;

    private SweepFixture fixture;

    @BeforeEach
    void copyTheTour() throws Exception {
        fixture = SweepFixture.wallTour(dir, 60);
    }

    private Sweep load(String json) throws Exception {
        return new SweepLoader().load(fixture.file("s.json", json));
    }

    private String refused(String json) throws Exception {
        Path file = fixture.file("s.json", json);
        try {
            new SweepLoader().load(file);
        } catch (SweepException e) {
            return e.getMessage().replace(file.toString(), "s.json");
        }
        throw new AssertionError("accepted: " + json);
    }

    @Test
    void axesAreCrossedKeyPathsOfOneAxisZippedAndSeedsChangeFastest() throws Exception {
        Sweep sweep = load("""
                {"name": "s", "scenarios": ["wall-tour.json"], "seeds": {"from": 5, "to": 6},
                 "axes": [{"network.loss": [0, 0.1, 0.3]},
                          {"environment.windMps": [0, 2], "environment.gustMps": [0, 1]}],
                 %s}""".formatted(GOAL));
        assertThat(sweep.runs()).hasSize(3 * 2 * 2);
        assertThat(sweep.schema().parameterColumns()).extracting(Column::name)
                .containsExactly("network_loss", "environment_wind_mps", "environment_gust_mps");
        assertThat(sweep.runs()).extracting(RunSpec::seed).startsWith(5L, 6L, 5L, 6L);
        assertThat(sweep.runs().get(0).parameterValues()).containsExactly(0.0, 0.0, 0.0);
        assertThat(sweep.runs().get(2).parameterValues()).containsExactly(0.0, 2.0, 1.0);
        assertThat(sweep.runs().get(11).parameterValues()).containsExactly(0.3, 2.0, 1.0);
        assertThat(sweep.runs().get(11).scenarioJson()).contains("\"loss\" : 0.3").contains("\"gustMps\" : 1");
        assertThat(sweep.runs()).extracting(RunSpec::run).containsExactly(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11);
        assertThat(sweep.runs().get(3).key()).isEqualTo("{\"scenario\":\"wall-tour.json\",\"network.loss\":0,"
                + "\"environment.windMps\":2,\"environment.gustMps\":1,\"seed\":6}");
    }

    @Test
    void teamsGiveTheRobotEntriesTheirPlatformsInTurn() throws Exception {
        Sweep sweep = load("""
                {"name": "s", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 1},
                 "teams": {"creates": ["irobot-create"], "drones": ["ardrone2"]},
                 "axes": [{"robots[*].heading": [0, 1.5]}], %s}""".formatted(GOAL));
        assertThat(sweep.runs()).hasSize(4);
        assertThat(sweep.schema().parameterColumns()).extracting(Column::name)
                .containsExactly("team_name", "robots_all_heading");
        assertThat(sweep.runs().get(2).parameterValues()).containsExactly("drones", 0.0);
        assertThat(sweep.runs().get(2).scenarioJson()).contains("\"platform\" : \"ardrone2\"");
        assertThat(sweep.runs().get(3).scenarioJson()).contains("\"heading\" : 1.5");
    }

    @Test
    void aValueTheScenarioRefusesIsAnErrorAtThatValueInTheSweepFile() throws Exception {
        assertThat(refused("""
                {"name": "s", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 2},
                 "axes": [{"network.loss": [0,
                    2]}], %s}""".formatted(GOAL)))
                .startsWith("s.json:3:")
                .contains("axes[0].network.loss[1]: in wall-tour.json, 2 is refused: network.loss:");
    }

    @Test
    void aMisspeltKeyPathIsAnErrorAtItsAxis() throws Exception {
        assertThat(refused("""
                {"name": "s", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 2},
                 "axes": [{"network.los": [0.1]}], %s}""".formatted(GOAL)))
                .startsWith("s.json:2:")
                .contains("axes[0].network.los[0]: in wall-tour.json, 0.1 is refused: network: unknown key 'los'");
        assertThat(refused("""
                {"name": "s", "scenarios": ["wall-tour.json"], "seeds": {"from": 1, "to": 2},
                 "axes": [{"netwrk.loss": [0.1]}], %s}""".formatted(GOAL)))
                .startsWith("s.json:2:")
                .contains("axes[0].netwrk.loss[0]: in wall-tour.json, 0.1 is refused: unknown key 'netwrk'; known keys here: app,");
    }

    @Test
    void badFilesAreRefusedWithTheirLineAndKey() throws Exception {
        String base = "\"name\": \"s\", \"scenarios\": [\"wall-tour.json\"], \"seeds\": {\"from\": 1, \"to\": 2}";
        assertThat(refused("{" + base + ", " + GOAL + ",\n \"axis\": []}"))
                .startsWith("s.json:2:2: unknown key 'axis'; known keys here: axes, goal, name, scenarios, seeds, teams");
        assertThat(refused("{" + base + ", " + GOAL + ",\n \"axes\": [{\"network.loss\": [0, 0.1],\n"
                + " \"environment.windMps\": [1]}]}"))
                .startsWith("s.json:3:")
                .contains("1 values, but network.loss has 2: the key paths of one axis are taken together");
        assertThat(refused("{" + base + ", " + GOAL + ", \"axes\": [{\"network..loss\": [0]}]}"))
                .contains("axes[0].network..loss: not a key path of a scenario");
        assertThat(refused("{" + base + ", " + GOAL + ", \"axes\": [{\"robots[3].platform\": [\"ardrone2\"]}]}"))
                .contains("in wall-tour.json: robots has 1 entry, so there is no [3]");
        assertThat(refused("{" + base + ", " + GOAL + ", \"axes\": [{\"seed\": [1, 2]}]}"))
                .contains("'seed' is not swept: the sweep's 'seeds' are the runs' seeds");
        assertThat(refused("{" + base + "}")).contains("scenarios[0]: the runs of wall-tour.json have no goal");
        assertThat(refused("{" + base + ", \"goal\": {\"noViolations\": [\"D3\"]}}"))
                .contains("goal.noViolations[0]: one of D1, D2, F1, F2, A1, not \"D3\"");
        assertThat(refused("{" + base + ", \"goal\": {}}")).contains("goal: the goal has no condition");
        assertThat(refused("{\"name\": \"s\", \"scenarios\": [\"missing.json\"], \"seeds\": {\"from\": 1, \"to\": 2}, "
                + GOAL + "}")).contains("scenarios[0]: ").contains("missing.json: no such file");
        assertThat(refused("{\"name\": \"s\", \"scenarios\": [\"wall-tour.json\"], \"seeds\": {\"from\": 3, \"to\": 2}, "
                + GOAL + "}")).contains("seeds.to: 'to' (2) is below 'from' (3)");
        assertThat(refused("{" + base + ", " + GOAL + ", \"name\": \"t\"}")).contains("the key 'name' is given twice in one object");
        assertThat(refused("{" + base + ", " + GOAL + ", \"axes\": [{\"network.loss\": [0, 0.1, 0.2, 0.3, 0.4, 0.5, "
                + "0.6, 0.7, 0.8, 0.9]}, {\"network.delayMs\": " + List.of(1, 2, 3, 4, 5, 6, 7, 8, 9, 10) + "}, "
                + "{\"network.jitterMs\": " + List.of(1, 2, 3, 4, 5, 6, 7, 8, 9, 10) + "}, {\"environment.windMps\": "
                + List.of(1, 2, 3, 4, 5, 6, 7, 8, 9, 10) + "}, {\"environment.gustMps\": "
                + List.of(1, 2, 3, 4, 5, 6, 7, 8, 9, 10) + "}, {\"robots[0].heading\": "
                + List.of(1, 2, 3, 4, 5, 6, 7, 8, 9, 10) + "}]}"))
                .contains("the sweep has more than 1,000,000 runs; split it");
    }

    @Test
    void aScenarioEntryAddsConditionsOfItsOwnToTheSweepsGoal() throws Exception {
        java.nio.file.Files.copy(fixture.scenario(), fixture.scenario().resolveSibling("tour-2.json"));
        Sweep sweep = load("""
                {"name": "s", "seeds": {"from": 1, "to": 1},
                 "scenarios": ["wall-tour.json", {"file": "tour-2.json", "goal": {"ended": "until", "variables": {"leg": 4},
                               "noViolations": ["D1"]}}],
                 "goal": {"ended": "allDone", "noViolations": ["F1"]}}""");
        assertThat(sweep.runs()).extracting(RunSpec::goal).containsExactly(
                new Goal("allDone", null, java.util.Map.of(), List.of(), null, List.of("F1")),
                new Goal("until", null, java.util.Map.of("leg", com.fasterxml.jackson.databind.node.IntNode.valueOf(4)),
                        List.of(), null, List.of("D1", "F1")));
    }
}
