package org.starl.runtime.avoid;

/**
 * Where a robot learns of the robots around it, for collision avoidance. On a real robot it is
 * the position feed (a motion-capture server sends every robot's fix, and the robot keeps the
 * others'); in the simulator it is the world, seen with the scenario's sensor noise within a
 * sensing range. Runs on the robot's clock.
 */
public interface NeighbourSource {

    /** A robot that senses nobody: it does not avoid other robots. */
    NeighbourSource NONE = (xMm, yMm, rangeMm, into) -> { };

    /**
     * Adds to {@code into} every other robot whose centre is within {@code rangeMm} of
     * ({@code xMm}, {@code yMm}) in the plane, as last sensed; never the robot asking.
     */
    void senseNear(double xMm, double yMm, double rangeMm, SensedRobots into);
}
