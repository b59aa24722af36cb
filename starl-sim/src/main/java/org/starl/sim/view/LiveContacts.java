package org.starl.sim.view;

import java.util.Arrays;
import java.util.Comparator;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.sim.scenario.Scenario;

/**
 * Which robots of a live run are in contact, judged from their true positions after each slice
 * with the simulator's own rule: a robot touches a wall (the world's sides, and its ceiling for an
 * aerial robot), an obstacle, or another robot (in space if either is aerial, and only where the
 * scenario has robot contact). The simulator stops a robot short of what it would touch, by less
 * than it moves in one physics step, so "touching" here means within that step at the platform's
 * top speed, plus 1 mm: a robot that merely passes that close is marked too.
 *
 * <p>A robot is marked while it touches something and for {@link Snapshot#CONTACT_HOLD_S} after.
 * Robot pairs are found by sorting on x and sweeping (O(n log n) a slice), not all pairs.
 */
final class LiveContacts {
    private static final double STEP_S = 0.01;
    private static final double SLACK_MM = 1;

    private final ItemPosition min;
    private final ItemPosition max;
    private final Obstacles obstacles;
    private final boolean robotContact;
    private final double[] radiusMm;
    private final int[] dims;
    private final double[] toleranceMm;
    private final double reachMm;
    private final double[] lastTouchS;
    private final String[] lastWith;
    private final Integer[] byX;

    LiveContacts(Scenario scenario) {
        int n = scenario.robots().size();
        this.min = scenario.world().min();
        this.max = scenario.world().max();
        this.obstacles = scenario.obstacles();
        this.robotContact = scenario.robotContact();
        this.radiusMm = new double[n];
        this.dims = new int[n];
        this.toleranceMm = new double[n];
        this.lastTouchS = new double[n];
        this.lastWith = new String[n];
        this.byX = new Integer[n];
        double largestRadius = 0;
        double largestTolerance = 0;
        for (Scenario.RobotSpec robot : scenario.robots()) {
            int i = robot.id();
            radiusMm[i] = robot.parameters().radiusMm();
            dims[i] = robot.parameters().dims();
            toleranceMm[i] = robot.parameters().maxSpeedMmPerS() * STEP_S + SLACK_MM;
            largestRadius = Math.max(largestRadius, radiusMm[i]);
            largestTolerance = Math.max(largestTolerance, toleranceMm[i]);
            byX[i] = i;
        }
        this.reachMm = 2 * largestRadius + largestTolerance;
        Arrays.fill(lastTouchS, Double.NEGATIVE_INFINITY);
    }

    /** Looks at every robot at {@code positions} (by id), virtual time {@code tS}. */
    void observe(double tS, ItemPosition[] positions) {
        for (int i = 0; i < positions.length; i++) {
            String with = boundary(i, positions[i]);
            if (with != null) {
                touch(i, with, tS);
            }
        }
        if (!robotContact) {
            return;
        }
        Arrays.sort(byX, Comparator.comparingDouble(i -> positions[i].x()));
        for (int k = 0; k < byX.length; k++) {
            int a = byX[k];
            for (int m = k + 1; m < byX.length && positions[byX[m]].x() - positions[a].x() <= reachMm; m++) {
                int b = byX[m];
                double gapMm = gap(a, positions[a], b, positions[b]);
                if (gapMm < toleranceMm[a]) {
                    touch(a, "robot " + b, tS);
                }
                if (gapMm < toleranceMm[b]) {
                    touch(b, "robot " + a, tS);
                }
            }
        }
    }

    /** What robot {@code i} touches, or touched up to {@link Snapshot#CONTACT_HOLD_S} before {@code tS}; else null. */
    String contactWith(int i, double tS) {
        return tS - lastTouchS[i] <= Snapshot.CONTACT_HOLD_S ? lastWith[i] : null;
    }

    private void touch(int i, String with, double tS) {
        // Of several things touched at once, the first found names the contact: walls, obstacles, robots.
        if (lastTouchS[i] != tS) {
            lastTouchS[i] = tS;
            lastWith[i] = with;
        }
    }

    private String boundary(int i, ItemPosition p) {
        double r = radiusMm[i] + toleranceMm[i];
        if (p.x() < min.x() + r || p.x() > max.x() - r || p.y() < min.y() + r || p.y() > max.y() - r
                || dims[i] == 3 && p.z() > max.z() - r) {
            return "wall";
        }
        if (!obstacles.isEmpty() && obstacles.distanceMm(p, dims[i]) < r) {
            return "obstacle";
        }
        return null;
    }

    private double gap(int a, ItemPosition pa, int b, ItemPosition pb) {
        boolean inSpace = dims[a] == 3 || dims[b] == 3;
        double dx = pa.x() - pb.x();
        double dy = pa.y() - pb.y();
        double dz = inSpace ? pa.z() - pb.z() : 0;
        return Math.sqrt(dx * dx + dy * dy + dz * dz) - (radiusMm[a] + radiusMm[b]);
    }
}
