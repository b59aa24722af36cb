package org.starl.sweep.falsify;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.control.Controller;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.vars.ControlFlags;
import org.starl.runtime.vars.VariableHolder;
import org.starl.sweep.SweepFixture;

/**
 * The falsifier on the wall tour (one Create, four way-points): from where the robot starts, it
 * is all done between about 31.5 s and 37 s, so a deadline of 35 s is missed from some starts.
 * Both methods find such a start; the result is the same for any number of jobs; a planted
 * controller is caught.
 */
class FalsifierTest {
    private static final String SEARCH = """
            {"parameters": {"robots[0].start[0]": [300, 2000], "robots[0].start[1]": [300, 2800]},
             "objective": "goalSlack", "deadlineS": 35, "method": "%s", "budget": %d, "searches": 2, "seed": 3}""";

    @TempDir
    Path dir;

    private SweepFixture fixture;

    @BeforeEach
    void copyTheTour() throws Exception {
        fixture = SweepFixture.wallTour(dir, 45);
    }

    private Search search(String method, int budget) throws Exception {
        return new SearchLoader().load(fixture.file(method + ".json", SEARCH.formatted(method, budget)),
                fixture.scenario());
    }

    @Test
    void cmaesAndRandomSearchFindAStartThatMissesTheDeadline() throws Exception {
        for (String method : List.of("cmaes", "random")) {
            Search search = search(method, 16);
            Falsifier.Result result = new Falsifier(search).run(2, Falsifier.Listener.SILENT);
            assertThat(result.runs()).as(method).hasSize(16);
            assertThat(result.runs()).extracting(FalsifyRun::run).containsExactlyElementsOf(
                    java.util.stream.IntStream.range(0, 16).boxed().toList());
            assertThat(result.foundCounterexample()).as(method).isTrue();
            FalsifyRun worst = result.worst();
            assertThat(worst.objective()).isNegative();
            assertThat(worst.objective()).isEqualTo(worst.report().value("goalSlack"));
            assertThat(result.runs()).allSatisfy(run -> assertThat(run.objective()).isGreaterThanOrEqualTo(
                    worst.objective()));
            assertThat(result.runs().get(result.firstCounterexample()).isCounterexample()).isTrue();
            assertThat(result.runs().subList(0, result.firstCounterexample()))
                    .noneMatch(FalsifyRun::isCounterexample);
            assertThat(worst.values()).hasSize(2);
            assertThat(worst.values().get(0)).isBetween(300.0, 2000.0);
        }
    }

    @Test
    void theSameSearchGivesTheSameFilesOnOneJobAsOnThree() throws Exception {
        Search search = search("cmaes", 12);
        Falsifier falsifier = new Falsifier(search);
        Falsifier.Result one = falsifier.run(1, Falsifier.Listener.SILENT);
        Falsifier.Result three = falsifier.run(3, Falsifier.Listener.SILENT);
        assertThat(three.runs()).isEqualTo(one.runs());
        assertThat(three.worst()).isEqualTo(one.worst());
        assertThat(three.firstCounterexample()).isEqualTo(one.firstCounterexample());
        FalsifyOutput.Written a = FalsifyOutput.write(falsifier, one, dir.resolve("one"));
        FalsifyOutput.Written b = FalsifyOutput.write(falsifier, three, dir.resolve("three"));
        assertThat(Files.readString(b.runs())).isEqualTo(Files.readString(a.runs()));
        assertThat(Files.readString(b.counterexample())).isEqualTo(Files.readString(a.counterexample()));
        assertThat(Files.mismatch(a.trace(), b.trace())).isEqualTo(-1);
        List<String> lines = Files.readAllLines(a.runs());
        assertThat(lines).hasSize(13);
        assertThat(lines.get(0)).isEqualTo("run,search,robots[0].start[0],robots[0].start[1],objective,D1,D2,F1,F2,A1,"
                + "unsafeClearance,unsafeDwell,smallestGap,goalSlack,refused");
        assertThat(lines.get(1)).startsWith("0,0,1150.0,1550.0,");
        assertThat(lines.get(2)).startsWith("1,1,");
        // The worst run, written out and run again, gives its values again.
        assertThat(a.reproduced()).isEqualTo(one.worst().report());
        assertThat(a.figures()).extracting(path -> path.getFileName().toString()).contains("trajectories.png");
        assertThat(a.progress()).exists();
        String scenario = Files.readString(a.counterexample());
        assertThat(scenario).contains("\"app\" : \"../apps/reach-avoid-tour/tour.starl\"")
                .contains(Double.toString(one.worst().values().get(0)));
    }

    @Test
    void stoppingAtTheFirstCounterexampleKeepsTheRunsUpToIt() throws Exception {
        Search search = search("random", 16);
        Falsifier.Result all = new Falsifier(search).run(2, Falsifier.Listener.SILENT);
        Falsifier.Result stopped = new Falsifier(search.withStopAtFirst(true)).run(2, Falsifier.Listener.SILENT);
        assertThat(stopped.firstCounterexample()).isEqualTo(all.firstCounterexample());
        assertThat(stopped.runs()).isEqualTo(all.runs().subList(0, all.firstCounterexample() + 1));
    }

    @Test
    void aCancelledSearchStopsStartingRunsAndSaysItWasCancelled() throws Exception {
        Falsifier falsifier = new Falsifier(search("random", 40));
        java.util.concurrent.atomic.AtomicInteger seen = new java.util.concurrent.atomic.AtomicInteger();
        Falsifier.Result result = falsifier.run(1, run -> {
            if (seen.incrementAndGet() == 3) {
                falsifier.cancel();
            }
        });
        assertThat(result.cancelled()).isTrue();
        assertThat(result.runs()).hasSize(3);
    }

    /** Says "done" at once after each call, wherever the robot is, and never moves it. */
    private static final class EagerController implements Controller, VariableHolder.Listener {
        private final ControllerFactory.Parts parts;
        private final VariableHolder.ControllerPort flags;

        EagerController(ControllerFactory.Parts parts) {
            this.parts = parts;
            this.flags = parts.holder().claimControllerPort();
        }

        @Override
        public void start() {
            parts.holder().addListener(this);
        }

        @Override
        public void halt() {
            parts.tracker().hold();
        }

        @Override
        public void positionLost() {
            parts.tracker().hold();
        }

        @Override
        public void positionRegained() {
        }

        @Override
        public void reachAvoidCalled() {
            parts.clock().schedule(parts.parameters().controlPeriodMicros(), () -> flags.setFlags(ControlFlags.DONE));
        }
    }

    @Test
    void aPlantedControllerThatSaysDoneTooEarlyIsACounterexampleOfD1() throws Exception {
        Search search = new SearchLoader().load(fixture.file("d1.json", """
                {"parameters": {"robots[0].start[0]": [300, 2000]}, "objective": "D1", "budget": 4, "searches": 1}"""),
                fixture.scenario());
        Falsifier.Result honest = new Falsifier(search).run(2, Falsifier.Listener.SILENT);
        assertThat(honest.foundCounterexample()).isFalse();
        assertThat(honest.worst().objective()).isPositive();
        Falsifier.Result planted = new Falsifier(search, EagerController::new).run(2, Falsifier.Listener.SILENT);
        assertThat(planted.firstCounterexample()).isEqualTo(0);
        assertThat(planted.worst().report().find("D1").orElseThrow().why()).contains("robot 0 set done");
    }
}
