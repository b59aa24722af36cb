package org.starl.runtime.avoid;

import org.starl.runtime.geom.PlanarLengths;

/**
 * Optimal reciprocal collision avoidance (ORCA: van den Berg, Guy, Lin and Manocha,
 * "Reciprocal n-body collision avoidance", 2011) for one robot in the plane: each neighbour
 * adds the half-plane of velocities that keep the two robots apart for the time horizon, given
 * that the neighbour takes its share of the avoiding; each static obstacle adds a half-plane
 * that lets the robot approach it only as fast as its clearance allows. The new velocity is the
 * one nearest the preferred velocity that satisfies them all ({@link VelocityProgram}); when
 * that is impossible the obstacles' half-planes are kept and the neighbours' are violated as
 * little as possible.
 *
 * <p>Use: {@link #begin}, then every {@link #addObstacle} (obstacles first: they are the hard
 * constraints), then every {@link #addNeighbour}, then {@link #solve}. One instance per robot,
 * reused every control step. All lengths in mm, speeds in mm/s, times in s.
 */
public final class ReciprocalAvoidance {
    private final HalfPlanes planes = new HalfPlanes();
    private final VelocityProgram program = new VelocityProgram();
    private double selfX;
    private double selfY;
    private double selfVx;
    private double selfVy;
    private double radiusMm;
    private int obstacleCount;
    private boolean neighboursAdded;

    /**
     * Starts a step for a robot (a disc of {@code radiusMm} round its reference point) at
     * ({@code xMm}, {@code yMm}) moving at ({@code vxMmPerS}, {@code vyMmPerS}).
     */
    public void begin(double xMm, double yMm, double vxMmPerS, double vyMmPerS, double radiusMm) {
        planes.clear();
        this.selfX = xMm;
        this.selfY = yMm;
        this.selfVx = vxMmPerS;
        this.selfVy = vyMmPerS;
        this.radiusMm = radiusMm;
        this.obstacleCount = 0;
        this.neighboursAdded = false;
    }

    /**
     * A static obstacle: the robot may close on it, along the unit normal (normalX, normalY)
     * pointing from the obstacle to the robot, at most at {@code spareMm / horizonS}. A negative
     * {@code spareMm} (closer than it should be) asks the robot to move away.
     */
    public void addObstacle(double normalX, double normalY, double spareMm, double horizonS) {
        if (neighboursAdded) {
            throw new IllegalStateException("obstacles go before neighbours: they are the hard constraints");
        }
        double allowedApproach = spareMm / horizonS;
        // Velocities v with normal . v >= -allowedApproach: the line through -allowedApproach * normal,
        // directed so that the permitted side is on its left.
        planes.add(-allowedApproach * normalX, -allowedApproach * normalY, normalY, -normalX);
        obstacleCount++;
    }

    /**
     * Another robot, a disc of {@code radiusMm} at ({@code xMm}, {@code yMm}) moving at
     * ({@code vxMmPerS}, {@code vyMmPerS}); this robot takes {@code responsibility} of the
     * avoiding (½ when both avoid; 1 for a robot that will not).
     *
     * @param horizonS  how far ahead collisions are avoided
     * @param stepS     the control period: a robot already overlapping is moved apart within it
     * @param tieAngle  a direction (radians) to part in if the two are exactly on top of each other
     */
    public void addNeighbour(double xMm, double yMm, double vxMmPerS, double vyMmPerS, double radiusMm,
                             double responsibility, double horizonS, double stepS, double tieAngle) {
        neighboursAdded = true;
        double relPx = xMm - selfX;
        double relPy = yMm - selfY;
        double relVx = selfVx - vxMmPerS;
        double relVy = selfVy - vyMmPerS;
        double distanceSquared = relPx * relPx + relPy * relPy;
        double combined = this.radiusMm + radiusMm;
        double combinedSquared = combined * combined;
        double directionX;
        double directionY;
        double ux;
        double uy;
        if (distanceSquared > combinedSquared) {
            // Apart: the velocity obstacle is the cone to the neighbour, cut off at the horizon.
            double wx = relVx - relPx / horizonS;
            double wy = relVy - relPy / horizonS;
            double wLengthSquared = wx * wx + wy * wy;
            double along = wx * relPx + wy * relPy;
            if (along < 0 && along * along > combinedSquared * wLengthSquared) {
                // Nearest the cut-off circle.
                double wLength = Math.sqrt(wLengthSquared);
                double unitX = wx / wLength;
                double unitY = wy / wLength;
                directionX = unitY;
                directionY = -unitX;
                double push = combined / horizonS - wLength;
                ux = push * unitX;
                uy = push * unitY;
            } else {
                // Nearest a leg of the cone.
                double leg = Math.sqrt(distanceSquared - combinedSquared);
                if (HalfPlanes.det(relPx, relPy, wx, wy) > 0) {
                    directionX = (relPx * leg - relPy * combined) / distanceSquared;
                    directionY = (relPx * combined + relPy * leg) / distanceSquared;
                } else {
                    directionX = -(relPx * leg + relPy * combined) / distanceSquared;
                    directionY = -(-relPx * combined + relPy * leg) / distanceSquared;
                }
                double onLeg = relVx * directionX + relVy * directionY;
                ux = onLeg * directionX - relVx;
                uy = onLeg * directionY - relVy;
            }
        } else {
            // Overlapping already: part within one control step.
            double wx = relVx - relPx / stepS;
            double wy = relVy - relPy / stepS;
            double wLength = PlanarLengths.length(wx, wy);
            double unitX;
            double unitY;
            if (wLength < 1e-9) {
                // Exactly on top of each other and at rest relative to each other: part along the tie direction.
                unitX = -Math.cos(tieAngle);
                unitY = -Math.sin(tieAngle);
                wLength = 0;
            } else {
                unitX = wx / wLength;
                unitY = wy / wLength;
            }
            directionX = unitY;
            directionY = -unitX;
            double push = combined / stepS - wLength;
            ux = push * unitX;
            uy = push * unitY;
        }
        planes.add(selfVx + responsibility * ux, selfVy + responsibility * uy, directionX, directionY);
    }

    /**
     * True if the velocity (vx, vy) keeps clear of every neighbour added so far, to within
     * {@code toleranceMmPerS} (the obstacles' constraints are not asked).
     */
    public boolean permitsAmongNeighbours(double vxMmPerS, double vyMmPerS, double toleranceMmPerS) {
        for (int i = obstacleCount; i < planes.size(); i++) {
            if (planes.violation(i, vxMmPerS, vyMmPerS) > toleranceMmPerS) {
                return false;
            }
        }
        return true;
    }

    /**
     * The safe velocity nearest (preferredX, preferredY) within {@code maxSpeedMmPerS}; read it
     * with {@link #velocityX()} and {@link #velocityY()}.
     *
     * @return true if it meets every constraint, false if the neighbours' could not all be met
     */
    public boolean solve(double preferredX, double preferredY, double maxSpeedMmPerS) {
        return program.solve(planes, obstacleCount, maxSpeedMmPerS, preferredX, preferredY);
    }

    /** The velocity the last {@link #solve} found, mm/s. */
    public double velocityX() {
        return program.resultX();
    }

    /** The velocity the last {@link #solve} found, mm/s. */
    public double velocityY() {
        return program.resultY();
    }
}
