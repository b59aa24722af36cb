package org.starl.runtime.position;

import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.ItemPosition;

/**
 * Where a robot's position fixes, and the positions of the bodies around it, come from: on a
 * real robot the localisation server's UDP feed, judged for plausibility and watched for
 * staleness ({@link FeedPositionSource}); in the simulator the sensed pose the simulator
 * pushes ({@link PushedPositions}). A {@link org.starl.runtime.RobotHost} connects one to its
 * robot and is told, through {@link Robot}, the fixes it may believe and whether the robot's
 * position is known.
 */
public interface PositionSource {

    /** The bodies around the robot, as its controller avoids them ({@link NeighbourSource#NONE}: none). */
    NeighbourSource neighbours();

    /** Tells {@code robot} of fixes from now on; called once, as the robot is wired, before {@link #start()}. */
    void connect(Robot robot);

    /**
     * The robot is wired and waits for its position: a source that knows it now says so at
     * once ({@link Robot#known()}), a feed at its first believed fix. Called once, on the clock.
     */
    void start();

    /** The robot stops: say nothing more. On the clock. */
    void stop();

    /** Releases what the source holds (a socket), once the robot's clock has stopped. */
    default void close() {
    }

    /** What a source tells the robot it serves; on the robot's clock unless said otherwise. */
    interface Robot {
        /** A fix of the robot that can be believed. */
        void fixed(ItemPosition position, double yawRad);

        /** The robot's position is known: for the first time (the program starts), or again after {@link #lost}. */
        void known();

        /** The robot's position is not known any more, for {@code why} (for the log): it must hold. */
        void lost(String why);

        /** The source failed for good, for {@code reason}; from any thread. */
        void failed(String reason);
    }
}
