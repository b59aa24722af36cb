package org.starl.sim.engine;

import java.util.Arrays;
import java.util.function.LongSupplier;

/**
 * Whether a run's windows share their robots among the threads or run them all on the run's
 * thread, chosen as the run goes by how fast each way is: sharing pays only when a window's work
 * outweighs waking the other threads and waiting for the last of them, which depends on the
 * team, the program and the machine (on a 2-core machine the way-point race of 64 Creates ran
 * slower on two threads, that of 256 faster). The trace is the same either way, so the way may
 * change between any two windows.
 *
 * <p>The run starts on one thread. After {@link #FIRST_WAIT_WINDOWS} windows, and then from time
 * to time, it runs a trial: {@link #TRIAL_PAIRS} pairs of consecutive blocks of
 * {@link #BLOCK_WINDOWS} windows, one block of each pair shared and the other not (which comes
 * first alternates), each timed on the wall clock. Blocks, not single windows: a shared window
 * right after one alone pays for waking the other thread and for moving half the team's data to
 * its core, which a run that stays shared mostly does not (timed window by window, shared windows
 * lost by 1.2 to 2 times in the race of 256 Creates, which two threads run faster). Two
 * neighbouring blocks do nearly the same work, while the work of a run changes a lot from one
 * second to the next (a new way-point makes every robot plan at once), so the trial compares the
 * two ways pair by pair: the median of the pairs' ratios decides. Sharing is taken up if it took
 * less than {@link #SWITCH_MARGIN} of the time, dropped if it took more than the inverse of it,
 * and otherwise the way stays as it was. A trial whose first {@link #EARLY_PAIRS} pairs all lie
 * beyond the margin on the same side decides then, from them: where one way is clearly the
 * faster, the other's blocks are what a trial costs (in the patrol of 64 Creates, where two
 * threads take twice the time, the four full trials of a minute's run share 1,024 of its some
 * 6,000 windows, and so cost about a sixth of its time; four that decide early, a twenty-fourth). A
 * trial that changes nothing doubles the wait for the next, up to {@link #LONGEST_WAIT_WINDOWS},
 * so a run whose best way is settled spends little time on the other; one that changes the way
 * starts the waits again.
 */
final class ThreadChoice {
    /** Windows before the first trial: some two seconds of virtual time, past the start. */
    static final int FIRST_WAIT_WINDOWS = 200;
    /** The longest wait between two trials, in windows. */
    static final int LONGEST_WAIT_WINDOWS = 6_400;
    /** Pairs of blocks a trial times. */
    static final int TRIAL_PAIRS = 16;
    /** Pairs after which a trial whose pairs all agree beyond the margin decides; even, as {@link #TRIAL_PAIRS} is. */
    static final int EARLY_PAIRS = 4;
    /** Windows in a block: some 0.15 s of virtual time. */
    static final int BLOCK_WINDOWS = 16;
    /** Sharing must take less than this share of the time to be taken up (its inverse to be dropped). */
    static final double SWITCH_MARGIN = 0.9;

    private final RobotWorkers workers;
    private final LongSupplier wallNanos;
    private boolean shared;
    private int waitWindows = FIRST_WAIT_WINDOWS;
    private int windowsUntilTrial = FIRST_WAIT_WINDOWS;
    /** Index of the pair being timed while a trial runs, else -1. */
    private int pair = -1;
    private boolean secondOfPair;
    /** Windows of the block being timed run so far. */
    private int blockWindows;
    private long blockStartNanos;
    private long sharedNanos;
    private long aloneNanos;
    /** Shared time over time alone, pair by pair. */
    private final double[] ratios = new double[TRIAL_PAIRS];
    private int trials;
    private int switches;

    /**
     * @param workers   the run's threads, whose sharing this sets
     * @param wallNanos a monotonic wall clock, in nanoseconds
     */
    ThreadChoice(RobotWorkers workers, LongSupplier wallNanos) {
        this.workers = workers;
        this.wallNanos = wallNanos;
        workers.share(false);
    }

    /** Before each window, on the run's thread. */
    void windowStarting() {
        if (pair < 0) {
            if (--windowsUntilTrial > 0) {
                return;
            }
            pair = 0;
            secondOfPair = false;
            blockWindows = 0;
        }
        if (blockWindows == 0) {
            workers.share(blockShared());
            blockStartNanos = wallNanos.getAsLong();
        }
    }

    /** The first block of an even pair is shared, of an odd pair alone; the second, the other way. */
    private boolean blockShared() {
        return (pair % 2 == 0) != secondOfPair;
    }

    /** After each window, on the run's thread. */
    void windowEnded() {
        if (pair < 0 || ++blockWindows < BLOCK_WINDOWS) {
            return;
        }
        blockWindows = 0;
        long tookNanos = wallNanos.getAsLong() - blockStartNanos;
        if (blockShared()) {
            sharedNanos = tookNanos;
        } else {
            aloneNanos = tookNanos;
        }
        if (!secondOfPair) {
            secondOfPair = true;
            return;
        }
        secondOfPair = false;
        // Blocks too short for the clock to tell count as a tie.
        ratios[pair] = aloneNanos <= 0 ? (sharedNanos <= 0 ? 1 : Double.POSITIVE_INFINITY)
                : (double) sharedNanos / aloneNanos;
        pair++;
        // Past the early pairs no later check can succeed: the early pairs are among those it looks at.
        if (pair == TRIAL_PAIRS || pair == EARLY_PAIRS && allBeyondTheMargin()) {
            decide();
        }
    }

    /** True if every pair timed so far found sharing faster beyond the margin, or every one slower. */
    private boolean allBeyondTheMargin() {
        boolean allFaster = true;
        boolean allSlower = true;
        for (int k = 0; k < pair; k++) {
            allFaster &= ratios[k] < SWITCH_MARGIN;
            allSlower &= ratios[k] > 1 / SWITCH_MARGIN;
        }
        return allFaster || allSlower;
    }

    private void decide() {
        double[] sorted = Arrays.copyOf(ratios, pair);
        Arrays.sort(sorted);
        // The trial decides after EARLY_PAIRS or TRIAL_PAIRS pairs, both even: the median is of the middle two.
        double median = (sorted[pair / 2 - 1] + sorted[pair / 2]) / 2;
        boolean choice = median < SWITCH_MARGIN || (shared && median <= 1 / SWITCH_MARGIN);
        trials++;
        if (choice != shared) {
            switches++;
            waitWindows = FIRST_WAIT_WINDOWS;
        } else {
            waitWindows = Math.min(LONGEST_WAIT_WINDOWS, 2 * waitWindows);
        }
        shared = choice;
        workers.share(shared);
        pair = -1;
        windowsUntilTrial = waitWindows;
    }

    /** True while the windows share their robots among the threads, trials apart. */
    boolean shared() {
        return shared;
    }

    /** How many trials have been decided. */
    int trials() {
        return trials;
    }

    /** How many trials changed the way. */
    int switches() {
        return switches;
    }
}
