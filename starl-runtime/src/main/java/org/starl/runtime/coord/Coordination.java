package org.starl.runtime.coord;

import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.time.Clock;

/**
 * One robot's coordination services, wired together: the failure detector, the leader
 * election over it, barriers, set consensus and the locks of atomic blocks (both led by the
 * leader). All run
 * on the robot's clock over its message channel.
 */
public final class Coordination {
    private final FailureDetector detector;
    private final LeaderElection election;
    private final Barriers barriers;
    private final LockService locks;
    private final SetConsensus consensus;

    /** The services of robot {@code channel.selfId()} of {@code participants}. */
    public Coordination(MessageChannel channel, int participants, Clock clock, SharedMemory shared,
                        CoordConfig config) {
        detector = new FailureDetector(channel, participants, clock, config);
        election = new LeaderElection(detector);
        barriers = new Barriers(channel, clock, config, detector);
        locks = new LockService(channel, clock, config, election, shared);
        consensus = new SetConsensus(channel, clock, config, detector, election);
    }

    /** Starts heartbeats, barrier reports, lock and consensus retries. */
    public void start() {
        detector.start();
        barriers.start();
        locks.start();
        consensus.start();
    }

    /** Stops sending; this robot will be suspected by its peers. */
    public void stop() {
        consensus.stop();
        locks.stop();
        barriers.stop();
        detector.stop();
    }

    /** True while the services run: started (the program coordinates) and not stopped. */
    public boolean running() {
        return detector.running();
    }

    /**
     * What this robot still waits for from the group, each service answering for its own
     * part: undecided proposals, a barrier it cannot pass yet, locks it wants, an election
     * not settled. Read-only and cheap (a few counts), so a host may ask often; on the robot's
     * clock like everything else here.
     */
    public PendingWork pendingWork() {
        int undecided = consensus.undecidedKeys();
        long barrier = barriers.waitingAt();
        int wanted = locks.wantedLocks();
        boolean settling = detector.settling();
        if (undecided == 0 && barrier == 0 && wanted == 0 && !settling) {
            return PendingWork.NONE;
        }
        return new PendingWork(undecided, barrier, wanted, settling);
    }

    /** The failure detector. */
    public FailureDetector detector() {
        return detector;
    }

    /** The leader election. */
    public LeaderElection election() {
        return election;
    }

    /** The barriers. */
    public Barriers barriers() {
        return barriers;
    }

    /** Set consensus. */
    public SetConsensus consensus() {
        return consensus;
    }

    /** The locks of atomic blocks. */
    public LockService locks() {
        return locks;
    }
}
