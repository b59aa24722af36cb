package org.starl.runtime.platform;

import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;

/**
 * A platform's closed-loop way-point follower (paper §3.1): from the recorded pose and one
 * way-point, it commands the platform's actuators. It knows nothing of obstacles. One
 * tracker per robot (or per simulated edge in the planner); it may keep state between steps.
 */
public interface WaypointTracker {

    /**
     * One control step towards {@code waypoint}.
     *
     * @param current the recorded pose ({@code currentPos} and heading)
     * @param dtS     seconds since the previous step (the control period)
     */
    void step(Pose current, ItemPosition waypoint, double dtS);

    /**
     * One control step following a velocity in the plane, as collision avoidance asks: the
     * robot's reference point (its centre, or for a unicycle the point
     * {@link AvoidanceParameters#referenceAheadMm()} ahead of its axle) should move at
     * ({@code vxMmPerS}, {@code vyMmPerS}); an aircraft keeps heading for {@code waypoint}'s
     * height. A platform whose tracker cannot follow a velocity directly is steered, by this
     * default, towards the point one second ahead along it.
     */
    default void followVelocity(Pose current, double vxMmPerS, double vyMmPerS, ItemPosition waypoint, double dtS) {
        ItemPosition p = current.position();
        step(current, new ItemPosition(p.x() + vxMmPerS, p.y() + vyMmPerS, waypoint.z()), dtS);
    }

    /** Holds position: stops a ground robot, makes an aircraft hover. */
    void hold();

    /**
     * True if {@link #hold()} keeps the robot where it is (wheels stopped). False if the robot
     * then drifts, as a hovering aircraft does in wind: once a call is {@code done}, the
     * controller keeps stepping such a tracker towards the target, so the robot stays there.
     */
    default boolean holdsStill() {
        return true;
    }
}
