package org.starl.runtime.coord;

/**
 * Leader election by the lowest trusted id, a bully-style rule that needs no messages of its
 * own: the failure detector's heartbeats are the election. Once the detector has
 * {@link FailureDetector#settled() settled}, the leader is the lowest id this robot trusts
 * (itself included); before that it is unknown (-1). All live, connected robots whose
 * detectors agree choose the same leader; a leader that crashes or is cut off stops being
 * trusted after the suspicion timeout, and the next lowest live id takes over, so
 * re-election takes at most the timeout plus one heartbeat period after the last heartbeat.
 */
public final class LeaderElection {
    private final FailureDetector detector;
    private int lastLeader = -1;
    private long epoch;

    /** An election over {@code detector}'s trust. */
    public LeaderElection(FailureDetector detector) {
        this.detector = detector;
    }

    /** The leader's id, or -1 while this robot does not know it yet. */
    public int leader() {
        int leader = peekLeader();
        if (leader != lastLeader) {
            lastLeader = leader;
            if (leader >= 0) {
                epoch++;
            }
        }
        return leader;
    }

    /**
     * The leader {@link #leader()} would name now, without counting a change in the
     * {@link #epoch()}: a read for observers other than the program (the simulator's
     * {@code allDone} check), which must not change what the robot has seen.
     */
    public int peekLeader() {
        // The lowest trusted id: the detector lists them in ascending order, this robot's always among them.
        return detector.settled() ? detector.trusted()[0] : -1;
    }

    /** How many times this robot has seen the leader change to a known robot: its local epoch. */
    public long epoch() {
        leader();
        return epoch;
    }
}
