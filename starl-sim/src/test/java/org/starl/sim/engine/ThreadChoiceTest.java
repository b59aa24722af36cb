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

    /** The windows of a trial that decides after its first pairs. */
    private static int earlyTrialWindows() {
        return 2 * ThreadChoice.EARLY_PAIRS * ThreadChoice.BLOCK_WINDOWS;
    }

    @Test
    void theRunStartsAloneAndTakesUpSharingWhenATrialFindsItFaster() {
        assertThat(workers.alone()).isTrue();
        assertThat(run(ThreadChoice.FIRST_WAIT_WINDOWS - 1, 50, 100)).as("before the first trial").isZero();
        // The trial: half its windows each way; every pair finds sharing twice as fast, so it decides early.
        assertThat(run(earlyTrialWindows(), 50, 100)).isEqualTo(earlyTrialWindows() / 2);
        assertThat(choice.trials()).isEqualTo(1);
        assertThat(choice.shared()).isTrue();
        assertThat(run(ThreadChoice.FIRST_WAIT_WINDOWS - 1, 50, 100)).isEqualTo(ThreadChoice.FIRST_WAIT_WINDOWS - 1);
        assertThat(choice.switches()).isEqualTo(1);
    }

    @Test
    void aTrialWhoseFirstPairsDisagreeTimesAllItsPairs() {
        run(ThreadChoice.FIRST_WAIT_WINDOWS - 1, 50, 100);
        // Sharing is faster, but by less than the margin in every pair: no early decision.
        assertThat(run(earlyTrialWindows(), 95, 100)).isEqualTo(earlyTrialWindows() / 2);
        assertThat(choice.trials()).isZero();
        run(trialWindows() - earlyTrialWindows(), 95, 100);
        assertThat(choice.trials()).isEqualTo(1);
        assertThat(choice.shared()).isFalse();
    }

    @Test
    void aTrialDecidesEarlyOnlyIfAllItsFirstPairsAgreeBeyondTheMargin() {
        run(ThreadChoice.FIRST_WAIT_WINDOWS - 1, 50, 100);
        // Three pairs find sharing twice as fast, the fourth as fast as alone: the trial goes on.
        run(6 * ThreadChoice.BLOCK_WINDOWS, 50, 100);
        run(2 * ThreadChoice.BLOCK_WINDOWS, 100, 100);
        assertThat(choice.trials()).isZero();
        run(trialWindows() - earlyTrialWindows(), 50, 100);
        assertThat(choice.trials()).isEqualTo(1);
        assertThat(choice.shared()).isTrue();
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
        runUntilTrials(1, 50, 100);
        assertThat(choice.shared()).isTrue();
        // Sharing now takes 5 % longer: within the margin, so it stays shared.
        runUntilTrials(2, 105, 100);
        assertThat(choice.shared()).isTrue();
        // 20 % longer: dropped.
        runUntilTrials(3, 120, 100);
        assertThat(choice.shared()).isFalse();
        assertThat(choice.switches()).isEqualTo(2);
    }

    /** Runs windows as {@link #run} does until {@code trials} trials have been decided. */
    private void runUntilTrials(int trials, long sharedNanos, long aloneNanos) {
        for (int window = 0; choice.trials() < trials; window++) {
            assertThat(window).as("windows before trial " + trials).isLessThan(ThreadChoice.LONGEST_WAIT_WINDOWS
                    + trialWindows());
            run(1, sharedNanos, aloneNanos);
        }
    }

    @Test
    void theWorkloadChangingFromBlockToBlockDoesNotDecide() {
        run(ThreadChoice.FIRST_WAIT_WINDOWS - 1, 50, 100);
        // Every fifth block is ten times the work (a way-point makes every robot plan), whichever way it runs, so
        // that some pairs find sharing ten times faster and some five times slower; the median of the pairs'
        // ratios still sees sharing take half the time.
        for (int window = 0; window < trialWindows(); window++) {
            long work = (window / ThreadChoice.BLOCK_WINDOWS) % 5 == 2 ? 10 : 1;
            choice.windowStarting();
            nowNanos += work * (workers.alone() ? 100 : 50);
            choice.windowEnded();
        }
        assertThat(choice.trials()).isEqualTo(1);
        assertThat(choice.shared()).isTrue();
    }
}
