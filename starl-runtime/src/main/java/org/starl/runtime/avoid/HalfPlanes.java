package org.starl.runtime.avoid;

/**
 * A growable list of half-planes in velocity space, each the velocities on the left of a
 * directed line (a point on it and a unit direction): what {@link VelocityProgram} solves.
 * Plain arrays, reused from one control step to the next: avoidance runs every control step
 * of every robot near another.
 */
final class HalfPlanes {
    private double[] pointX = new double[8];
    private double[] pointY = new double[8];
    private double[] directionX = new double[8];
    private double[] directionY = new double[8];
    private int size;

    void clear() {
        size = 0;
    }

    int size() {
        return size;
    }

    /** Adds the half-plane left of the line through (px, py) along the unit vector (dx, dy). */
    void add(double px, double py, double dx, double dy) {
        if (size == pointX.length) {
            int capacity = 2 * size;
            pointX = java.util.Arrays.copyOf(pointX, capacity);
            pointY = java.util.Arrays.copyOf(pointY, capacity);
            directionX = java.util.Arrays.copyOf(directionX, capacity);
            directionY = java.util.Arrays.copyOf(directionY, capacity);
        }
        pointX[size] = px;
        pointY[size] = py;
        directionX[size] = dx;
        directionY[size] = dy;
        size++;
    }

    /** Copies the first {@code count} half-planes of {@code other} into this (cleared) list. */
    void copyFirst(HalfPlanes other, int count) {
        clear();
        for (int i = 0; i < count; i++) {
            add(other.pointX[i], other.pointY[i], other.directionX[i], other.directionY[i]);
        }
    }

    double pointX(int i) {
        return pointX[i];
    }

    double pointY(int i) {
        return pointY[i];
    }

    double directionX(int i) {
        return directionX[i];
    }

    double directionY(int i) {
        return directionY[i];
    }

    /** How far (vx, vy) lies outside half-plane i: positive outside, at most 0 inside. */
    double violation(int i, double vx, double vy) {
        return det(directionX[i], directionY[i], pointX[i] - vx, pointY[i] - vy);
    }

    static double det(double ax, double ay, double bx, double by) {
        return ax * by - ay * bx;
    }
}
