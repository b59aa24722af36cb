package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * The choice between sharing a run's windows among the threads and running them alone, on a
 * wall clock the test drives: each window takes as long as the test says for the way it runs.
 */
class ThreadChoiceTest {
    private final RobotWorkers workers = new RobotWorkers(2);
    private long nowNanos;
    private final ThreadChoice choice = new ThreadChoice(workers, () -> nowNanos);

    @AfterEach
    void stopTheWorkers() {
        workers.close();
    }

    /** Runs {@code windows} windows, each taking {@code sharedNanos} if shared, {@code aloneNanos} if not. */
    private int run(int windows, long sharedNanos, long aloneNanos) {
        int shared = 0;
        for (int i = 0; i < windows; i++) {
            choice.windowStarting();
            boolean sharing = !workers.alone();
            shared += sharing ? 1 : 0;
            nowNanos += sharing ? sharedNanos : aloneNanos;
            choice.windowEnded();
        }
        return shared;
    }

    private static int trialWindows() {
        return 2 * ThreadChoice.TRIAL_PAIRS * ThreadChoice.BLOCK_WINDOWS;
    }

    @Test
    void theRunStartsAloneAndTakesUpSharingWhenATrialFindsItFaster() {
        assertThat(workers.alone()).isTrue();
        assertThat(run(ThreadChoice.FIRST_WAIT_WINDOWS - 1, 50, 100)).as("before the first trial").isZero();
        // The trial: half its windows each way.
        assertThat(run(trialWindows(), 50, 100)).isEqualTo(trialWindows() / 2);
        assertThat(choice.trials()).isEqualTo(1);
        assertThat(choice.shared()).isTrue();
        assertThat(run(ThreadChoice.FIRST_WAIT_WINDOWS - 1, 50, 100)).isEqualTo(ThreadChoice.FIRST_WAIT_WINDOWS - 1);
        assertThat(choice.switches()).isEqualTo(1);
    }

    @Test
    void sharingThatIsSlowerIsNeverTakenUpAndTheTrialsGrowRarer() {
        int windows = 200_000;
        int shared = run(windows, 200, 100);
        assertThat(choice.shared()).isFalse();
        assertThat(choice.switches()).isZero();
        // The waits double up to the longest: a few trials, and few windows shared, in a long run.
        assertThat(choice.trials()).isBetween(6, 6 + windows / ThreadChoice.LONGEST_WAIT_WINDOWS);
        assertThat((double) shared / windows).isLessThan(0.1);
    }

    @Test
    void withinTheMarginTheWayStaysAsItWas() {
        run(ThreadChoice.FIRST_WAIT_WINDOWS + trialWindows(), 50, 100);
        assertThat(choice.shared()).isTrue();
        // Sharing now takes 5 % longer: within the margin, so it stays shared.
        run(ThreadChoice.FIRST_WAIT_WINDOWS + trialWindows(), 105, 100);
        assertThat(choice.trials()).isEqualTo(2);
        assertThat(choice.shared()).isTrue();
        // 20 % longer: dropped.
        run(2 * ThreadChoice.FIRST_WAIT_WINDOWS + trialWindows(), 120, 100);
        assertThat(choice.trials()).isEqualTo(3);
        assertThat(choice.shared()).isFalse();
        assertThat(choice.switches()).isEqualTo(2);
    }

    @Test
    void theWorkloadChangingFromBlockToBlockDoesNotDecide() {
        // Every fourth pair of blocks is ten times the work (a way-point makes every robot plan), whichever way
        // it runs; the median of the pairs' ratios still sees sharing take half the time.
        for (int window = 0; window < ThreadChoice.FIRST_WAIT_WINDOWS + trialWindows(); window++) {
            long work = (window / (2 * ThreadChoice.BLOCK_WINDOWS)) % 4 == 3 ? 10 : 1;
            choice.windowStarting();
            nowNanos += work * (workers.alone() ? 100 : 50);
            choice.windowEnded();
        }
        assertThat(choice.trials()).isEqualTo(1);
        assertThat(choice.shared()).isTrue();
    }
}
