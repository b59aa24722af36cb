package org.starl.sim.view;

import java.util.List;
import java.util.Map;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;

/**
 * What the view draws at one moment, immutable so that the run's thread can hand it to the
 * Swing thread as a whole. Live runs and replays both make these.
 *
 * @param status a line of text for the clock: the speed-up, paused, how the run ended
 */
public record Snapshot(String scenario, double tS, String status, ItemPosition worldMin, ItemPosition worldMax,
                       Obstacles obstacles, List<ItemPosition> waypoints, List<Robot> robots) {

    /** How long after a contact a robot is still drawn with the contact mark. */
    public static final double CONTACT_HOLD_S = 0.5;

    /**
     * One robot: pose in mm and radians, flags, target (or null), plan, trail and variables.
     *
     * @param contactWith what the robot touches or touched in the last {@link #CONTACT_HOLD_S}
     *                    ({@code "wall"}, {@code "obstacle"}, {@code "robot 3"}), or null: no mark
     */
    public record Robot(int id, String platform, boolean aerial, double radiusMm, double x, double y, double z,
                        double yaw, boolean active, boolean done, boolean failed, ItemPosition target,
                        List<ItemPosition> plan, List<ItemPosition> trail, boolean crashed, boolean radioOn,
                        Map<String, String> variables, String contactWith) {
    }
}
