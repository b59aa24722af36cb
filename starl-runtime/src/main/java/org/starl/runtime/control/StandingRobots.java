package org.starl.runtime.control;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.avoid.SensedRobots;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarLengths;
import org.starl.runtime.geom.RoundObstacle;

/**
 * The robots standing still round a robot, as obstacles its planner keeps clear of. Avoidance
 * steers round other robots only locally, so a robot can be caught in a pocket that robots
 * done at their own targets close on the way it wants to go, and each retry would plan the
 * same straight leg into the same pocket (docs/semantics.md §3, "Blocked"). A plan that counts
 * the robots standing there as columns finds the way round them.
 *
 * <p>Counted: the {@link #MOST} nearest robots within {@link #REACH_MM} that move slower than
 * {@link CollisionAvoider#STANDING_MM_PER_S} and whose heights overlap the robot's. Each is a
 * column as wide as its body and the clearance avoidance keeps beyond it, so the plan leaves
 * room to pass; narrowed, if need be, so that the start and the target keep the planner's
 * clearance from it. A robot nearer the start or the target than that allows (a target another
 * robot stands on) is not counted: it stays a matter for avoidance and the blocked give-up.
 */
final class StandingRobots {
    /** How far away a standing robot still counts, mm: a pocket is a few robots across. */
    static final double REACH_MM = 5000;
    /** The most standing robots counted, nearest first: the plan's cost grows with each. */
    static final int MOST = 8;

    private final NeighbourSource neighbours;
    private final double bodyRadiusMm;
    private final double avoidanceClearanceMm;
    private final double referenceAheadMm;
    private final double planClearanceMm;
    private final int dims;
    private final SensedRobots sensed = new SensedRobots();

    /**
     * @param avoidanceClearanceMm what avoidance keeps beyond the bodies
     * @param referenceAheadMm     how far ahead of its centre avoidance steers the robot's point
     * @param planClearanceMm      what the planner keeps from an obstacle: the robot's radius and its margin
     */
    StandingRobots(NeighbourSource neighbours, double bodyRadiusMm, double avoidanceClearanceMm,
                   double referenceAheadMm, double planClearanceMm, int dims) {
        this.neighbours = neighbours;
        this.bodyRadiusMm = bodyRadiusMm;
        this.avoidanceClearanceMm = avoidanceClearanceMm;
        this.referenceAheadMm = referenceAheadMm;
        this.planClearanceMm = planClearanceMm;
        this.dims = dims;
    }

    /** The robots standing round a robot at {@code start} bound for {@code target}, as columns. */
    Obstacles near(ItemPosition start, ItemPosition target) {
        sensed.clear();
        neighbours.senseNear(start.x(), start.y(), REACH_MM, sensed);
        List<Column> candidates = new ArrayList<>();
        for (int k = 0; k < sensed.size(); k++) {
            double verticalReachMm = bodyRadiusMm + sensed.radiusMm(k) + avoidanceClearanceMm;
            if (!CollisionAvoider.standing(sensed, k) || CollisionAvoider.apartInHeight(
                    dims, sensed.zMm(k), sensed.zMm(k) - start.z(), verticalReachMm)) {
                continue;
            }
            double fromStartMm = PlanarLengths.length(sensed.xMm(k) - start.x(), sensed.yMm(k) - start.y());
            double fromTargetMm = PlanarLengths.length(sensed.xMm(k) - target.x(), sensed.yMm(k) - target.y());
            double radiusMm = Math.min(sensed.radiusMm(k) + avoidanceClearanceMm + referenceAheadMm,
                    Math.min(fromStartMm, fromTargetMm) - planClearanceMm);
            if (radiusMm >= sensed.radiusMm(k)) {
                candidates.add(new Column(fromStartMm, k, radiusMm));
            }
        }
        // Nearest first, and in the order sensed between equals: the same robots for the same sensing.
        candidates.sort(Comparator.comparingDouble(Column::fromStartMm).thenComparingInt(Column::index));
        List<Obstacle> columns = new ArrayList<>();
        for (Column column : candidates.subList(0, Math.min(MOST, candidates.size()))) {
            int k = column.index();
            columns.add(RoundObstacle.column(new ItemPosition(sensed.xMm(k), sensed.yMm(k), sensed.zMm(k)),
                    column.radiusMm()));
        }
        return columns.isEmpty() ? Obstacles.NONE : new Obstacles(columns);
    }

    /** A standing robot, the {@code index}-th sensed, {@code fromStartMm} away, as a column of {@code radiusMm}. */
    private record Column(double fromStartMm, int index, double radiusMm) {
    }
}
