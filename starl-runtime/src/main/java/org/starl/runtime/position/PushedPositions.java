package org.starl.runtime.position;

import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.geom.ItemPosition;

/**
 * Fixes handed in by whoever measures them, believed as they come: the simulator pushes each
 * robot's sensed pose here. The position counts as known from the start and never goes stale,
 * so the program starts as soon as the robot does.
 */
public final class PushedPositions implements PositionSource {
    private final NeighbourSource neighbours;
    private Robot robot;

    /** Fixes pushed with {@link #push}; {@code neighbours}: the bodies around the robot. */
    public PushedPositions(NeighbourSource neighbours) {
        this.neighbours = neighbours;
    }

    /** A fix of the robot, now; on the robot's clock. */
    public void push(ItemPosition position, double yawRad) {
        robot.fixed(position, yawRad);
    }

    @Override
    public NeighbourSource neighbours() {
        return neighbours;
    }

    @Override
    public void connect(Robot robot) {
        this.robot = robot;
    }

    @Override
    public void start() {
        robot.known();
    }

    @Override
    public void stop() {
    }
}
