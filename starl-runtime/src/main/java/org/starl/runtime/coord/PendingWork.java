package org.starl.runtime.coord;

/**
 * What one robot still waits for from its group, as {@link Coordination#pendingWork()} reports
 * it: work the coordination services have been asked for here and have not finished. A program
 * waiting on any of it has no enabled block, yet it is not finished.
 *
 * @param undecidedKeys    consensus keys this robot proposed (or accepted) a value for and whose
 *                         decision it has not learned yet
 * @param waitingAtBarrier the barrier this robot has reached and cannot pass yet, 0 if none
 * @param wantedLocks      locks of atomic blocks this robot has requested and not yet released
 *                         (waiting for a grant, or holding one)
 * @param electionSettling true while the failure detector runs and has not settled, so that
 *                         {@code leader()} is still -1 and nothing led by the leader can finish
 */
public record PendingWork(int undecidedKeys, long waitingAtBarrier, int wantedLocks, boolean electionSettling) {

    /** Nothing pending. */
    public static final PendingWork NONE = new PendingWork(0, 0, 0, false);

    /** True if anything at all is pending. */
    public boolean any() {
        return undecidedKeys > 0 || waitingAtBarrier > 0 || wantedLocks > 0 || electionSettling;
    }
}
