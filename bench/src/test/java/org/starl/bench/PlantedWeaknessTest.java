package org.starl.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sim.check.SemanticsChecker;
import org.starl.sim.check.Trace;
import org.starl.sim.check.Violation;
import org.starl.sweep.falsify.Falsifier;
import org.starl.sweep.falsify.FalsifyOutput;
import org.starl.sweep.falsify.Search;

/**
 * Each planted weakness is found by CMA-ES within its search file's budget, and the run found
 * shows the weakness itself when its trace is checked, not only a negative number.
 */
class PlantedWeaknessTest {
    private static final int JOBS = 2;

    @TempDir
    Path dir;

    private FalsifyOutput.Written found(String name) throws Exception {
        PlantedWeakness weakness = PlantedWeakness.ALL.stream().filter(w -> w.name().equals(name)).findFirst()
                .orElseThrow();
        Search search = weakness.load(dir).withStopAtFirst(true);
        Falsifier falsifier = new Falsifier(search, weakness.controllers());
        Falsifier.Result result = falsifier.run(JOBS, Falsifier.Listener.SILENT);
        assertThat(result.foundCounterexample()).as("a counterexample within %d runs", search.budget()).isTrue();
        assertThat(result.worst().objective()).isNegative();
        return FalsifyOutput.write(falsifier, result, dir.resolve("out"));
    }

    @Test
    void theLegTolerantControllerIsCaughtSettingDoneTooEarly() throws Exception {
        FalsifyOutput.Written written = found("leg-tolerance");
        List<Violation> violations = new SemanticsChecker().check(Trace.read(written.trace()));
        assertThat(violations).extracting(Violation::property).contains("D1");
    }

    @Test
    void windCarriesTheDroneIntoTheNoFlyZoneAndTheCallFails() throws Exception {
        FalsifyOutput.Written written = found("no-fly-wind");
        Trace trace = Trace.read(written.trace());
        assertThat(trace.robots().get(0).events()).anyMatch(e -> e instanceof Trace.Flags f && f.failed());
    }

    @Test
    void someStartsMakeTheRaceMissItsDeadline() throws Exception {
        FalsifyOutput.Written written = found("race-deadline");
        // The run stops when all are done, so a trace that ends after the deadline missed it.
        assertThat(Trace.read(written.trace()).endS()).isGreaterThan(65);
    }
}
