package org.starl.sim.engine;

import java.util.Arrays;

/**
 * Contact between robots after a physics step: takes every robot's position before the step
 * and the position its plant model proposes after it, and cuts steps back until no two
 * robots overlap.
 *
 * <p>The rule, pair by pair: a pair is in conflict if, after the step, the two bodies overlap
 * (by more than {@link #SLACK_MM}, which only absorbs rounding) and more deeply than they did
 * before the step. A conflict is resolved by cutting back the steps of the robots in it, in
 * two levels, the robot that has lost less of its step first (both, if level): first a robot
 * keeps only the part of its step along the other's surface (it slides: the component
 * towards the other's centre before the step is removed); if it is in conflict again, it
 * stays where it was. A robot that did not move, or has crashed, is never moved. Every robot
 * whose position changed has its neighbours checked again, Gauss–Seidel style, until a pass
 * changes nothing.
 *
 * <p>Why this holds: the positions before the step had no conflict (by induction over the
 * steps), so a robot put back where it was cannot be in conflict with a neighbour that is
 * also where it was; and two robots that both slide against the line of their centres before
 * the step, or one that slides against one that stayed, end at least as far apart as they
 * were. Each robot goes up a level at most twice, so the passes end; after
 * {@link #MAX_PASSES} of them, a robot still in conflict is put back where it was, and so in
 * turn is any robot that is then in conflict with it (each at most once). So at the end no
 * two robots overlap by more than {@link #SLACK_MM}, unless they overlapped before the step,
 * and then no more deeply than before. A slide never takes a robot back against its motion,
 * and a robot whose slid position would touch an obstacle or the world's side stays where it
 * was: contact pushes no robot into a wall.
 *
 * <p>Robots that overlap before a step can only have been placed so. Such a robot, if it
 * moves, is first pushed out along the line of centres, by up to the overlap and up to its
 * own step (never back behind where it was along its motion), so the two come apart as soon
 * as one of them moves.
 *
 * <p>Ground robots (dims 2) move in the plane; a pair is measured in space if either robot is
 * aerial. Neighbours come from a {@link SpatialGrid} built on the proposed positions, queried
 * with a margin for how far a step can be cut back, so the cost is per neighbour, not per pair;
 * the positions are the world's own arrays, and only robots that contact moves cost more than
 * a look at their step.
 *
 * <p>One concept in one class, though long: the rule and the argument above are of the whole
 * algorithm, whose per-robot arrays every part of it reads and writes.
 */
final class ContactSolver {
    /** Passes over the robots whose position changed before every robot still in conflict stays where it was. */
    static final int MAX_PASSES = 16;
    /** Overlap allowed for rounding: a pair this close counts as touching, not overlapping. */
    static final double SLACK_MM = 1e-6;

    private static final byte FREE = 0;
    private static final byte SLID = 1;
    private static final byte HELD = 2;

    /** Says whether a robot at a position would touch an obstacle or leave the world. */
    interface Walls {
        boolean blocked(int robot, double x, double y, double z);
    }

    /** Told of each pair of robots in contact (both ways round, the other named). */
    interface Touch {
        void touched(int robot, int other);
    }

    private final double[] radiusMm;
    private final int[] dims;
    private final double largestRadiusMm;
    private final SpatialGrid grid;
    private final Walls walls;
    private final Touch touch;

    /** The world's arrays: positions before the step; proposed, then resolved, positions; who may move. */
    private final double[] px;
    private final double[] py;
    private final double[] pz;
    private final double[] x;
    private final double[] y;
    private final double[] z;
    private final boolean[] movable;

    /** For a robot contact moved: where its plant put it (and the grid holds it) ... */
    private final double[] gx;
    private final double[] gy;
    private final double[] gz;
    /** ... and its proposed position, pushed out of a robot it was placed overlapping. */
    private final double[] qx;
    private final double[] qy;
    private final double[] qz;
    private final byte[] level;
    private final boolean[] adjusted;
    private final int[] adjustedList;
    private int adjustedCount;
    private final boolean[] queued;
    /** False once a robot was found overlapping no other before a step: contact makes no new overlaps. */
    private final boolean[] mayOverlap;
    private int[] pass;
    private int passSize;
    private int[] next;
    private int nextSize;
    private double marginMm;
    private double largestPushedStepMm;
    private boolean holdOnly;
    private int passes;
    /** Made once the grid is set: each walks it. */
    private final Neighbours neighbours;
    private final Overlaps overlaps;

    /**
     * A solver for the robots whose positions before a step are {@code px, py, pz} and whose
     * proposed positions are {@code x, y, z} when {@link #solve} is called, which writes the
     * resolved positions back into them; a robot with {@code movable} false (crashed) stays.
     */
    ContactSolver(double[] radiusMm, int[] dims, double largestRadiusMm, SpatialGrid grid, Walls walls, Touch touch,
                  double[] px, double[] py, double[] pz, double[] x, double[] y, double[] z, boolean[] movable) {
        int n = radiusMm.length;
        this.radiusMm = radiusMm;
        this.dims = dims;
        this.largestRadiusMm = largestRadiusMm;
        this.grid = grid;
        this.walls = walls;
        this.touch = touch;
        this.px = px;
        this.py = py;
        this.pz = pz;
        this.x = x;
        this.y = y;
        this.z = z;
        this.movable = movable;
        this.gx = new double[n];
        this.gy = new double[n];
        this.gz = new double[n];
        this.qx = new double[n];
        this.qy = new double[n];
        this.qz = new double[n];
        this.level = new byte[n];
        this.adjusted = new boolean[n];
        this.adjustedList = new int[n];
        this.queued = new boolean[n];
        this.mayOverlap = new boolean[n];
        Arrays.fill(mayOverlap, true);
        this.pass = new int[n];
        this.next = new int[n];
        this.neighbours = new Neighbours();
        this.overlaps = new Overlaps();
    }

    /**
     * Resolves contact: afterwards {@code x, y, z} hold where every robot ends the step, and
     * {@link #adjustedCount} and {@link #adjustedRobot} say which robots contact moved. The grid
     * must hold the proposed positions.
     */
    void solve() {
        int n = radiusMm.length;
        for (int k = 0; k < adjustedCount; k++) {
            adjusted[adjustedList[k]] = false;
        }
        adjustedCount = 0;
        double largestSquaredStep = 0;
        passSize = 0;
        for (int i = 0; i < n; i++) {
            double dx = x[i] - px[i];
            double dy = y[i] - py[i];
            double dz = z[i] - pz[i];
            if (movable[i] && (dx != 0 || dy != 0 || dz != 0)) {
                level[i] = FREE;
                pass[passSize++] = i;
                largestSquaredStep = Math.max(largestSquaredStep, dx * dx + dy * dy + dz * dz);
            } else {
                level[i] = HELD;
            }
        }
        // Every robot is within its step of where the grid holds it: at the start or the end of it.
        double largestStepMm = Math.sqrt(largestSquaredStep);
        marginMm = largestStepMm + SLACK_MM;
        largestPushedStepMm = largestStepMm;
        double largestPushMm = 0;
        for (int k = 0; k < passSize; k++) {
            if (mayOverlap[pass[k]]) {
                largestPushMm = Math.max(largestPushMm, pushOut(pass[k]));
            }
        }
        // A robot ends within its (pushed) step of its proposed position, slid or back at its
        // start, and that is within its push of where the grid holds it.
        marginMm = largestPushedStepMm + largestPushMm + SLACK_MM;
        holdOnly = false;
        passes = 0;
        while (passSize > 0) {
            if (passes == MAX_PASSES) {
                holdOnly = true;
            }
            passes++;
            nextSize = 0;
            for (int k = 0; k < passSize; k++) {
                neighbours.check(pass[k]);
            }
            int[] done = pass;
            pass = next;
            next = done;
            passSize = nextSize;
            for (int k = 0; k < passSize; k++) {
                queued[pass[k]] = false;
            }
            // Each pass in robot-id order, so that the same run resolves the same way.
            Arrays.sort(pass, 0, passSize);
        }
    }

    /** Passes the last {@link #solve} took (the ones that only hold robots back counted too). */
    int passes() {
        return passes;
    }

    /** How many robots the last {@link #solve} moved from where their plants put them. */
    int adjustedCount() {
        return adjustedCount;
    }

    /** The {@code k}-th of them, in the order contact first moved them. */
    int adjustedRobot(int k) {
        return adjustedList[k];
    }

    /** True if contact moved robot {@code i} from where its plant put it. */
    boolean adjusted(int i) {
        return adjusted[i];
    }

    /** True if contact put robot {@code i} back where it was before the step. */
    boolean heldBack(int i) {
        return adjusted[i] && level[i] == HELD;
    }

    /** The farthest, in the plane, that contact moved a robot from where its plant put it (and the grid holds it). */
    double largestAdjustmentMm() {
        double largest = 0;
        for (int k = 0; k < adjustedCount; k++) {
            int i = adjustedList[k];
            double dx = x[i] - gx[i];
            double dy = y[i] - gy[i];
            largest = Math.max(largest, dx * dx + dy * dy);
        }
        return Math.sqrt(largest);
    }

    /** Checks one robot against its neighbours, resolving each conflict as it is found. */
    private final class Neighbours {
        private final SpatialGrid.Walk walk = grid.walk();

        void check(int i) {
            for (int j = walk.from(x[i], y[i], radiusMm[i] + largestRadiusMm + marginMm); j >= 0; j = walk.next()) {
                if (j != i && conflict(i, j)) {
                    resolve(i, j);
                }
            }
        }
    }

    /** Finds the robots that robot {@code i} overlapped before the step, and the push out of them. */
    private final class Overlaps {
        private final SpatialGrid.Walk walk = grid.walk();
        boolean found;
        double pushX;
        double pushY;
        double pushZ;

        void find(int i) {
            found = false;
            pushX = 0;
            pushY = 0;
            pushZ = 0;
            for (int j = walk.from(px[i], py[i], radiusMm[i] + largestRadiusMm + marginMm); j >= 0; j = walk.next()) {
                if (j != i) {
                    add(i, j);
                }
            }
        }

        /** Robot {@code i}'s overlap with robot {@code j} before the step, if any, and i's push out of it. */
        private void add(int i, int j) {
            double reach = radiusMm[i] + radiusMm[j];
            double squaredBefore = squaredDistanceBefore(i, j);
            if (squaredBefore >= (reach - SLACK_MM) * (reach - SLACK_MM)) {
                return;
            }
            double before = Math.sqrt(squaredBefore);
            found = true;
            touch.touched(i, j);
            touch.touched(j, i);
            // Away from the other, in the robot's own space, by the overlap.
            double ax = px[i] - px[j];
            double ay = py[i] - py[j];
            double az = dims[i] == 3 ? pz[i] - pz[j] : 0;
            double length = Math.sqrt(ax * ax + ay * ay + az * az);
            if (length > 0) {
                double overlapMm = reach - before;
                pushX += overlapMm * ax / length;
                pushY += overlapMm * ay / length;
                pushZ += overlapMm * az / length;
            }
        }
    }

    private boolean spatial(int a, int b) {
        return dims[a] == 3 || dims[b] == 3;
    }

    /** Overlapping after the step (beyond the slack), and more deeply than before it. */
    private boolean conflict(int a, int b) {
        double reach = radiusMm[a] + radiusMm[b] - SLACK_MM;
        double dx = x[a] - x[b];
        double dy = y[a] - y[b];
        double dz = spatial(a, b) ? z[a] - z[b] : 0;
        double after = dx * dx + dy * dy + dz * dz;
        if (after >= reach * reach) {
            return false;
        }
        return after < squaredDistanceBefore(a, b);
    }

    private double squaredDistanceBefore(int a, int b) {
        double dx = px[a] - px[b];
        double dy = py[a] - py[b];
        double dz = spatial(a, b) ? pz[a] - pz[b] : 0;
        return dx * dx + dy * dy + dz * dz;
    }

    private void resolve(int a, int b) {
        touch.touched(a, b);
        touch.touched(b, a);
        while (level[a] != HELD || level[b] != HELD) {
            if (holdOnly) {
                hold(a);
                hold(b);
                return;
            }
            // Cut back the robot that has lost less of its step first; both, if they are level.
            int lowest = Math.min(level[a], level[b]);
            if (level[a] == lowest) {
                escalate(a, b);
            }
            if (level[b] == lowest) {
                escalate(b, a);
            }
            if (!conflict(a, b)) {
                return;
            }
        }
    }

    private void escalate(int i, int other) {
        if (level[i] == FREE) {
            slide(i, other);
        } else {
            hold(i);
        }
    }

    /** Keeps where robot {@code i}'s plant put it and its proposal, the first time contact moves it. */
    private void remember(int i) {
        if (!adjusted[i]) {
            adjusted[i] = true;
            adjustedList[adjustedCount++] = i;
            gx[i] = x[i];
            gy[i] = y[i];
            gz[i] = z[i];
            qx[i] = x[i];
            qy[i] = y[i];
            qz[i] = z[i];
        }
    }

    private void hold(int i) {
        if (level[i] == HELD) {
            return;
        }
        remember(i);
        level[i] = HELD;
        x[i] = px[i];
        y[i] = py[i];
        z[i] = pz[i];
        changed(i);
    }

    /**
     * Robot {@code i} keeps the part of its step that does not take it towards where
     * {@code other} was before the step (in its own space: the plane for a ground robot), so
     * it ends within its step of its proposed position. If that position is blocked by an
     * obstacle or the world's side, or lies behind its start along its plant's step (which a
     * push may have changed), it stays where it was.
     */
    private void slide(int i, int other) {
        remember(i);
        double dx = qx[i] - px[i];
        double dy = qy[i] - py[i];
        double dz = qz[i] - pz[i];
        double nx = px[other] - px[i];
        double ny = py[other] - py[i];
        double nz = dims[i] == 3 ? pz[other] - pz[i] : 0;
        double length = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (length > 0) {
            double towards = Math.max(0, (dx * nx + dy * ny + dz * nz) / length);
            dx -= towards * nx / length;
            dy -= towards * ny / length;
            dz -= towards * nz / length;
        }
        double toX = px[i] + dx;
        double toY = py[i] + dy;
        // An aircraft does not slide below where it was or would be: that may be under its floor.
        double toZ = dims[i] == 3 ? Math.max(pz[i] + dz, Math.min(pz[i], qz[i])) : qz[i];
        if (behind(i, toX, toY, toZ, gx[i], gy[i], gz[i]) || walls.blocked(i, toX, toY, toZ)) {
            hold(i);
            return;
        }
        level[i] = SLID;
        x[i] = toX;
        y[i] = toY;
        z[i] = toZ;
        changed(i);
    }

    /**
     * Robot {@code i} moves and overlapped another robot before the step (placed so): its
     * proposed position gets a push out of the other, along the line of their centres, by up to
     * the overlap and up to its own step, but never so far that it ends behind where it was
     * along its motion. Returns how far the push moved it (0 if there was none). A robot found
     * overlapping nothing is not looked at again: no contact makes a new overlap.
     */
    private double pushOut(int i) {
        double dx = x[i] - px[i];
        double dy = y[i] - py[i];
        double dz = z[i] - pz[i];
        double stepMm = Math.sqrt(dx * dx + dy * dy + dz * dz);
        overlaps.find(i);
        mayOverlap[i] = overlaps.found;
        double pushX = overlaps.pushX;
        double pushY = overlaps.pushY;
        double pushZ = overlaps.pushZ;
        double pushMm = Math.sqrt(pushX * pushX + pushY * pushY + pushZ * pushZ);
        if (pushMm == 0 || stepMm == 0) {
            return 0;
        }
        double scale = Math.min(pushMm, stepMm) / pushMm;
        double along = (pushX * dx + pushY * dy + pushZ * dz) * scale;
        if (along < 0) {
            // The step plus the push must not point back: (d + push) . d >= 0.
            scale *= Math.min(1, stepMm * stepMm / -along);
        }
        double toX = x[i] + scale * pushX;
        double toY = y[i] + scale * pushY;
        double toZ = dims[i] == 3 ? Math.max(z[i] + scale * pushZ, Math.min(pz[i], z[i])) : z[i];
        if (behind(i, toX, toY, toZ, x[i], y[i], z[i]) || walls.blocked(i, toX, toY, toZ)) {
            return 0;
        }
        remember(i);
        double movedMm = Math.sqrt((toX - gx[i]) * (toX - gx[i]) + (toY - gy[i]) * (toY - gy[i]));
        qx[i] = toX;
        qy[i] = toY;
        qz[i] = toZ;
        x[i] = toX;
        y[i] = toY;
        z[i] = toZ;
        double ax = toX - px[i];
        double ay = toY - py[i];
        double az = toZ - pz[i];
        largestPushedStepMm = Math.max(largestPushedStepMm, Math.sqrt(ax * ax + ay * ay + az * az));
        return movedMm;
    }

    /** True if robot {@code i} at {@code to} would be behind where it was, along its plant's step to {@code g}. */
    private boolean behind(int i, double toX, double toY, double toZ, double gX, double gY, double gZ) {
        return (toX - px[i]) * (gX - px[i]) + (toY - py[i]) * (gY - py[i]) + (toZ - pz[i]) * (gZ - pz[i]) < 0;
    }

    private void changed(int i) {
        if (!queued[i]) {
            queued[i] = true;
            next[nextSize++] = i;
        }
    }
}
