package org.starl.runtime.avoid;

import org.starl.runtime.geom.PlanarLengths;

/**
 * The small linear program of reciprocal collision avoidance (van den Berg, Guy, Lin and
 * Manocha, "Reciprocal n-body collision avoidance", 2011, §5.2): the velocity closest to the
 * preferred one that lies in every half-plane and within the speed limit, found by adding the
 * half-planes one at a time (randomised incremental linear programming in two dimensions,
 * expected linear time). When no velocity satisfies them all, the first {@code hardCount}
 * half-planes (static obstacles) are kept and the velocity that least violates the others is
 * taken: the robot never heads into an obstacle to avoid another robot.
 *
 * <p>Hand-written on plain doubles, with no allocation per solve: it runs every control step
 * of every robot that has another near it.
 */
final class VelocityProgram {
    private static final double EPSILON = 1e-9;

    private final HalfPlanes projected = new HalfPlanes();
    private double resultX;
    private double resultY;

    /** The velocity found by the last {@link #solve}, mm/s. */
    double resultX() {
        return resultX;
    }

    /** The velocity found by the last {@link #solve}, mm/s. */
    double resultY() {
        return resultY;
    }

    /**
     * Solves for the velocity nearest (preferredX, preferredY) within {@code maxSpeed} and the
     * half-planes; the first {@code hardCount} are never given up.
     *
     * @return true if every half-plane holds, false if some soft ones had to be violated
     */
    boolean solve(HalfPlanes planes, int hardCount, double maxSpeed, double preferredX, double preferredY) {
        int failedAt = solveIncremental(planes, maxSpeed, preferredX, preferredY, false);
        if (failedAt < planes.size()) {
            leastViolation(planes, hardCount, failedAt, maxSpeed);
            return false;
        }
        return true;
    }

    /**
     * Adds the half-planes in order, keeping the optimum; returns the number that held, or the
     * index of the first that could not be satisfied together with those before it.
     */
    private int solveIncremental(HalfPlanes planes, double maxSpeed, double optX, double optY, boolean directional) {
        if (directional) {
            // (optX, optY) is a unit direction: the optimum is the farthest point along it.
            resultX = optX * maxSpeed;
            resultY = optY * maxSpeed;
        } else if (optX * optX + optY * optY > maxSpeed * maxSpeed) {
            double length = PlanarLengths.length(optX, optY);
            resultX = optX / length * maxSpeed;
            resultY = optY / length * maxSpeed;
        } else {
            resultX = optX;
            resultY = optY;
        }
        for (int i = 0; i < planes.size(); i++) {
            if (planes.violation(i, resultX, resultY) > 0) {
                double keptX = resultX;
                double keptY = resultY;
                if (!solveOnLine(planes, i, maxSpeed, optX, optY, directional)) {
                    resultX = keptX;
                    resultY = keptY;
                    return i;
                }
            }
        }
        return planes.size();
    }

    /** The optimum on the boundary line of half-plane {@code line}, subject to those before it. */
    private boolean solveOnLine(HalfPlanes planes, int line, double maxSpeed, double optX, double optY,
                                boolean directional) {
        double px = planes.pointX(line);
        double py = planes.pointY(line);
        double dx = planes.directionX(line);
        double dy = planes.directionY(line);
        double along = px * dx + py * dy;
        double discriminant = along * along + maxSpeed * maxSpeed - (px * px + py * py);
        if (discriminant < 0) {
            // The line misses the speed limit's disc.
            return false;
        }
        double root = Math.sqrt(discriminant);
        double low = -along - root;
        double high = -along + root;
        for (int i = 0; i < line; i++) {
            double denominator = HalfPlanes.det(dx, dy, planes.directionX(i), planes.directionY(i));
            double numerator = HalfPlanes.det(planes.directionX(i), planes.directionY(i),
                    px - planes.pointX(i), py - planes.pointY(i));
            if (Math.abs(denominator) <= EPSILON) {
                if (numerator < 0) {
                    // Parallel, and this line lies outside the other half-plane.
                    return false;
                }
                continue;
            }
            double t = numerator / denominator;
            if (denominator >= 0) {
                high = Math.min(high, t);
            } else {
                low = Math.max(low, t);
            }
            if (low > high) {
                return false;
            }
        }
        double t;
        if (directional) {
            t = optX * dx + optY * dy > 0 ? high : low;
        } else {
            t = Math.max(low, Math.min(high, dx * (optX - px) + dy * (optY - py)));
        }
        resultX = px + t * dx;
        resultY = py + t * dy;
        return true;
    }

    /**
     * No velocity satisfies every half-plane: keeps the hard ones and minimises the largest
     * violation of the soft ones, from {@code from} on (the paper's three-dimensional program,
     * solved as a sequence of two-dimensional ones).
     */
    private void leastViolation(HalfPlanes planes, int hardCount, int from, double maxSpeed) {
        double distance = 0;
        for (int i = Math.max(from, hardCount); i < planes.size(); i++) {
            if (planes.violation(i, resultX, resultY) <= distance) {
                continue;
            }
            double dxI = planes.directionX(i);
            double dyI = planes.directionY(i);
            projected.copyFirst(planes, hardCount);
            for (int j = hardCount; j < i; j++) {
                double dxJ = planes.directionX(j);
                double dyJ = planes.directionY(j);
                double determinant = HalfPlanes.det(dxI, dyI, dxJ, dyJ);
                double pointX;
                double pointY;
                if (Math.abs(determinant) <= EPSILON) {
                    if (dxI * dxJ + dyI * dyJ > 0) {
                        // Same direction: the other line adds nothing.
                        continue;
                    }
                    pointX = 0.5 * (planes.pointX(i) + planes.pointX(j));
                    pointY = 0.5 * (planes.pointY(i) + planes.pointY(j));
                } else {
                    double s = HalfPlanes.det(dxJ, dyJ, planes.pointX(i) - planes.pointX(j),
                            planes.pointY(i) - planes.pointY(j)) / determinant;
                    pointX = planes.pointX(i) + s * dxI;
                    pointY = planes.pointY(i) + s * dyI;
                }
                double bisectorX = dxJ - dxI;
                double bisectorY = dyJ - dyI;
                double length = PlanarLengths.length(bisectorX, bisectorY);
                projected.add(pointX, pointY, bisectorX / length, bisectorY / length);
            }
            double keptX = resultX;
            double keptY = resultY;
            // Push as far as possible out of half-plane i's violation: along its inward normal.
            if (solveIncremental(projected, maxSpeed, -dyI, dxI, true) < projected.size()) {
                // Only rounding makes this fail: the previous result is then as good as any.
                resultX = keptX;
                resultY = keptY;
            }
            distance = planes.violation(i, resultX, resultY);
        }
    }
}
