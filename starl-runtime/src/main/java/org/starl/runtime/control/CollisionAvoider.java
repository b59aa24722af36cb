package org.starl.runtime.control;

import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.avoid.ReciprocalAvoidance;
import org.starl.runtime.avoid.SensedRobots;
import org.starl.runtime.avoid.VelocityEstimate;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarLengths;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.platform.AvoidanceParameters;
import org.starl.runtime.platform.PlatformParameters;

/**
 * Keeps one robot out of the other robots' way while it follows its route (docs/semantics.md
 * §3, "Other robots"). Each control step it asks its {@link NeighbourSource} for the robots that
 * could reach it within the time horizon; if its preferred velocity (towards the way-point)
 * would lead into one of them, it steers by reciprocal collision avoidance instead, with the
 * call's unsafe set and the world's sides as hard constraints, and keeps steering so until
 * no conflict has been seen for {@link #RELEASE_AFTER_MICROS}. Otherwise the tracker follows
 * the route as it would alone, so robots that never meet move exactly as without avoidance.
 *
 * <p>Who avoids how much: ½ each between two robots that both move; all of it for a robot that
 * stands still (it may not be avoiding: done, crashed, holding). A jammed robot (no progress
 * for 1.5 s) breaks the symmetry by id: with a robot of a lower id standing between it and its
 * way-point, it makes way (backs away from it, and to the right), so the lower id goes first.
 * Every robot prefers to pass on the right: its preferred velocity turns {@link #KEEP_RIGHT_RAD}
 * clockwise while the way ahead is blocked, so a head-on pair or a ring of robots does not
 * stand still in perfect symmetry.
 *
 * <p>Aircraft avoid each other in the horizontal plane, counting only robots whose heights
 * overlap theirs; a ground robot ignores an aircraft overhead.
 */
final class CollisionAvoider {
    /** How far ahead static obstacles are respected: a robot slows so as to reach one no sooner. */
    static final double OBSTACLE_HORIZON_S = 1.0;
    /** Kept beyond the radius from obstacles and the world's sides while avoiding, mm. */
    static final double CLEARANCE_MARGIN_MM = 10;
    /**
     * The turn of the preferred velocity to the right while the way ahead is blocked, rad: enough
     * that robots meeting in a crowd wheel round each other like traffic on a roundabout (0.15 rad
     * let 8 Creates of a swap jam at the centre and take 2.6 times their straight legs; 0.6 rad,
     * 1.15).
     */
    static final double KEEP_RIGHT_RAD = 0.6;
    /** A robot slower than this counts as standing still, mm/s. */
    static final double STANDING_MM_PER_S = 20;
    /** Avoidance keeps steering this long after its last conflict. */
    static final long RELEASE_AFTER_MICROS = 500_000;
    /** Approach speed per mm to the way-point, 1/s (as the trackers slow down near one). */
    static final double APPROACH_GAIN_PER_S = 1.5;
    /** Time constant of the robot's own velocity estimate, s. */
    static final double VELOCITY_FILTER_S = 0.15;
    /** A constraint is met if violated by no more than this, mm/s. */
    private static final double TOLERANCE_MM_PER_S = 1;
    /** Making way for a robot on the move counts as getting somewhere: it moves at least this fast, mm/s. */
    private static final double YIELD_TO_MOVING_MM_PER_S = 50;
    /** A jammed robot makes way for a lower id nearer than this gap between their bodies, mm. */
    static final double BLOCKING_GAP_MM = 300;
    /** How fast a robot makes way, as a fraction of its cruise speed. */
    static final double YIELD_SPEED_FRACTION = 0.5;

    private final int robotId;
    private final NeighbourSource neighbours;
    private final AvoidanceParameters avoidance;
    private final Workspace workspace;
    private final double bodyRadiusMm;
    private final double radiusMm;
    private final double aheadMm;
    private final double stepS;
    private final double rangeMm;
    private final ReciprocalAvoidance orca = new ReciprocalAvoidance();
    private final SensedRobots near = new SensedRobots();

    private final VelocityEstimate velocity = new VelocityEstimate(VELOCITY_FILTER_S);
    private long avoidingUntilMicros = Long.MIN_VALUE;
    private boolean yielding;
    private double velocityX;
    private double velocityY;
    private double goalX;
    private double goalY;
    private double awayX;
    private double awayY;
    private boolean makingWay;
    private double floorZ;
    private double ceilingZ;
    private ItemPosition heading;
    private boolean anyNear;

    CollisionAvoider(int robotId, NeighbourSource neighbours, PlatformParameters parameters, Workspace workspace) {
        this.robotId = robotId;
        this.neighbours = neighbours;
        this.avoidance = parameters.avoidance();
        this.workspace = workspace;
        this.bodyRadiusMm = parameters.radiusMm();
        this.aheadMm = avoidance.referenceAheadMm();
        // The disc avoidance steers: the body, seen from the reference point, plus the clearance.
        this.radiusMm = parameters.radiusMm() + aheadMm + avoidance.clearanceMm();
        this.stepS = parameters.controlPeriodS();
        // Two robots as large as this one, each at its cruise speed, meet within the horizon from here.
        this.rangeMm = 2 * radiusMm + 2 * avoidance.cruiseSpeedMmPerS() * avoidance.timeHorizonS()
                + 2 * CLEARANCE_MARGIN_MM;
    }

    /** A new call or a pause: the velocity estimate and the avoiding start again. */
    void reset() {
        velocity.reset();
        avoidingUntilMicros = Long.MIN_VALUE;
        yielding = false;
    }

    /**
     * One control step: decides whether the robot at {@code pose}, heading for {@code waypoint},
     * must steer round other robots.
     *
     * @param jammed true if the robot has made no progress lately
     * @return true if it must: then follow {@link #velocityX()}, {@link #velocityY()}
     */
    boolean steer(Pose pose, ItemPosition waypoint, Obstacles unsafe, long nowMicros, boolean jammed) {
        double cos = Math.cos(pose.yawRad());
        double sin = Math.sin(pose.yawRad());
        ItemPosition centre = pose.position();
        double px = centre.x() + aheadMm * cos;
        double py = centre.y() + aheadMm * sin;
        velocity.update(px, py, nowMicros);
        yielding = false;

        // Heading for the way-point: the reference point aims where it will be when the centre is there.
        double ex = waypoint.x() - centre.x();
        double ey = waypoint.y() - centre.y();
        double distance = PlanarLengths.length(ex, ey);
        double speed = Math.min(avoidance.cruiseSpeedMmPerS(), APPROACH_GAIN_PER_S * distance);
        double preferredX = distance > 0 ? ex / distance * speed : 0;
        double preferredY = distance > 0 ? ey / distance * speed : 0;

        goalX = distance > 0 ? ex / distance : 0;
        goalY = distance > 0 ? ey / distance : 0;
        awayX = 0;
        awayY = 0;
        makingWay = false;
        floorZ = Double.NEGATIVE_INFINITY;
        ceilingZ = Double.POSITIVE_INFINITY;
        near.clear();
        neighbours.senseNear(px, py, rangeMm, near);
        if (near.isEmpty()) {
            // Alone: nothing to do, and nothing spent on the obstacles (most robots, most of the time).
            return false;
        }
        orca.begin(px, py, velocity.xMmPerS(), velocity.yMmPerS(), radiusMm);
        anyNear = false;
        addObstacles(px, py, centre, unsafe);
        for (int k = 0; k < near.size(); k++) {
            addNeighbour(k, centre, jammed);
        }
        if (!anyNear) {
            return false;
        }
        boolean conflict = !orca.permitsAmongNeighbours(preferredX, preferredY, TOLERANCE_MM_PER_S);
        if (conflict) {
            avoidingUntilMicros = nowMicros + RELEASE_AFTER_MICROS;
        } else if (nowMicros >= avoidingUntilMicros) {
            return false;
        }
        if (makingWay) {
            // Jammed behind a robot with a lower id: back away from it, and to the right, so it can pass.
            double wayX = awayX + 0.5 * goalY;
            double wayY = awayY - 0.5 * goalX;
            double length = PlanarLengths.length(wayX, wayY);
            preferredX = wayX / length * YIELD_SPEED_FRACTION * avoidance.cruiseSpeedMmPerS();
            preferredY = wayY / length * YIELD_SPEED_FRACTION * avoidance.cruiseSpeedMmPerS();
        }
        // Pass on the right while the way ahead is blocked (not after: a robot circling a crowd of robots done
        // round its target would spiral); a jammed robot tries the left (pinned between a wall and a robot).
        double turn = !conflict ? 0 : jammed && !makingWay ? -KEEP_RIGHT_RAD : KEEP_RIGHT_RAD;
        double turnedX = preferredX * Math.cos(turn) + preferredY * Math.sin(turn);
        double turnedY = -preferredX * Math.sin(turn) + preferredY * Math.cos(turn);
        orca.solve(turnedX, turnedY, avoidance.cruiseSpeedMmPerS());
        velocityX = orca.velocityX();
        velocityY = orca.velocityY();
        heading = waypoint;
        if (floorZ > waypoint.z() || ceilingZ < waypoint.z()) {
            // Hold the height at which it clears the robots below and above it; where none, stay put.
            double z = floorZ <= ceilingZ ? Math.max(floorZ, Math.min(ceilingZ, waypoint.z())) : centre.z();
            heading = waypoint.withZ(z);
        }
        return true;
    }

    /**
     * The way-point to hold the height of, when {@link #steer} said to steer: the route's, or for
     * an aircraft over or under another robot the height that keeps them apart.
     */
    ItemPosition heading() {
        return heading;
    }

    /** The velocity to follow, mm/s, when {@link #steer} said so. */
    double velocityX() {
        return velocityX;
    }

    /** The velocity to follow, mm/s, when {@link #steer} said so. */
    double velocityY() {
        return velocityY;
    }

    /** True if, in the last step, the robot was jammed and made way for a lower-id robot on the move. */
    boolean yielding() {
        return yielding;
    }

    /** The unsafe set's obstacles and the world's sides within reach, each as one half-plane. */
    private void addObstacles(double px, double py, ItemPosition centre, Obstacles unsafe) {
        double keep = bodyRadiusMm + aheadMm + CLEARANCE_MARGIN_MM;
        double reach = keep + avoidance.cruiseSpeedMmPerS() * OBSTACLE_HORIZON_S;
        ItemPosition at = new ItemPosition(px, py, centre.z());
        for (Obstacle obstacle : unsafe.items()) {
            double d = obstacle.distanceMm(at, workspace.dims());
            if (d > reach || d <= 0) {
                continue;
            }
            // The way out of the obstacle: its distance's gradient, by central differences.
            double h = 1;
            double gx = obstacle.distanceMm(new ItemPosition(px + h, py, centre.z()), workspace.dims())
                    - obstacle.distanceMm(new ItemPosition(px - h, py, centre.z()), workspace.dims());
            double gy = obstacle.distanceMm(new ItemPosition(px, py + h, centre.z()), workspace.dims())
                    - obstacle.distanceMm(new ItemPosition(px, py - h, centre.z()), workspace.dims());
            double g = PlanarLengths.length(gx, gy);
            if (g < 1e-6) {
                // Straight above or below it (an aircraft): it does not constrain the plane.
                continue;
            }
            orca.addObstacle(gx / g, gy / g, d - keep, OBSTACLE_HORIZON_S);
        }
        // The world's sides keep the body's radius: a robot placed nearer than that is only asked not to come closer.
        double side = bodyRadiusMm + aheadMm;
        addSide(1, 0, px - workspace.min().x(), side, reach);
        addSide(-1, 0, workspace.max().x() - px, side, reach);
        addSide(0, 1, py - workspace.min().y(), side, reach);
        addSide(0, -1, workspace.max().y() - py, side, reach);
    }

    private void addSide(double nx, double ny, double distanceMm, double keepMm, double reachMm) {
        if (distanceMm <= reachMm) {
            orca.addObstacle(nx, ny, Math.max(0, distanceMm - keepMm), OBSTACLE_HORIZON_S);
        }
    }

    /**
     * True if another robot, its centre at height {@code otherZMm} and {@code dzMm} above this
     * one's, cannot meet this one: heights overlap only if the bodies could touch (within
     * {@code verticalReachMm}), and a ground robot ignores an aircraft overhead.
     */
    static boolean apartInHeight(int dims, double otherZMm, double dzMm, double verticalReachMm) {
        return (dims == 3 || otherZMm > 0) && Math.abs(dzMm) >= verticalReachMm;
    }

    /** True if the {@code k}-th of {@code robots} moves slower than {@link #STANDING_MM_PER_S} in the plane. */
    static boolean standing(SensedRobots robots, int k) {
        return robots.planarSpeedMmPerS(k) < STANDING_MM_PER_S;
    }

    /** The {@code k}-th robot sensed, as one more constraint on the velocity. */
    private void addNeighbour(int k, ItemPosition centre, boolean jammed) {
        int otherId = near.id(k);
        if (otherId == robotId) {
            return;
        }
        double verticalReach = bodyRadiusMm + near.radiusMm(k) + avoidance.clearanceMm();
        double dz = near.zMm(k) - centre.z();
        if (apartInHeight(workspace.dims(), near.zMm(k), dz, verticalReach)) {
            return;
        }
        if (workspace.dims() == 3
                && PlanarLengths.length(near.xMm(k) - centre.x(), near.yMm(k) - centre.y()) < verticalReach) {
            // Over or under it: neither climbs nor sinks into the other while they overlap in the plane.
            if (dz < 0) {
                floorZ = Math.max(floorZ, near.zMm(k) + verticalReach);
            } else {
                ceilingZ = Math.min(ceilingZ, near.zMm(k) - verticalReach);
            }
        }
        anyNear = true;
        boolean standing = standing(near, k);
        double responsibility = standing ? 1.0 : 0.5;
        double dx = near.xMm(k) - centre.x();
        double dy = near.yMm(k) - centre.y();
        // The gap is measured only where it can matter: between a jammed robot and a lower id.
        if (jammed && otherId < robotId && PlanarLengths.length(dx, dy) - radiusMm - near.radiusMm(k) < BLOCKING_GAP_MM
                && dx * goalX + dy * goalY > 0) {
            // A robot with a lower id stands between this one and its way-point: make way for it.
            double length = PlanarLengths.length(dx, dy);
            if (length > 0) {
                awayX -= dx / length;
                awayY -= dy / length;
            }
            makingWay = true;
            if (near.planarSpeedMmPerS(k) >= YIELD_TO_MOVING_MM_PER_S) {
                yielding = true;
            }
        }
        double tieAngle = otherId < robotId ? 0 : Math.PI;
        orca.addNeighbour(near.xMm(k), near.yMm(k), near.vxMmPerS(k), near.vyMmPerS(k), near.radiusMm(k),
                responsibility, avoidance.timeHorizonS(), stepS, tieAngle);
    }
}
