package org.starl.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.statistics.Statistics;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;

/**
 * The contact rule on its own, on crowds far denser than a program makes: whatever the steps,
 * no two robots end a step overlapping (beyond rounding), unless they overlapped before it,
 * and then no more deeply; no robot is pushed into a wall, moved back against its motion, or
 * moved at all if it could not move.
 */
class ContactSolverTest {
    private static final double CREATE_MM = 165;
    private static final double DRONE_MM = 340;
    private static final double SIDE_MM = 4000;
    /** Rounding allowed in the checks here, on top of the solver's own slack. */
    private static final double ROUNDING_MM = 1e-9;

    /** One step of a crowd: where each robot was, where its plant put it, and what it is. */
    private static final class Crowd {
        final int n;
        final double[] radiusMm;
        final int[] dims;
        final boolean[] movable;
        final double[][] before;
        final double[][] after;

        Crowd(int n) {
            this.n = n;
            radiusMm = new double[n];
            dims = new int[n];
            movable = new boolean[n];
            before = new double[n][3];
            after = new double[n][3];
        }

        boolean blocked(int i, double x, double y, double z) {
            double r = radiusMm[i];
            return x < r || x > SIDE_MM - r || y < r || y > SIDE_MM - r || (dims[i] == 3 && z > SIDE_MM - r);
        }

        double distance(double[] a, double[] b, boolean spatial) {
            double dz = spatial ? a[2] - b[2] : 0;
            return Math.sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + dz * dz);
        }
    }

    /**
     * A random dense crowd in a square patch of the world (sometimes by its sides): mixed
     * platforms, some crashed, a few placed overlapping, most stepping at the patch's centre;
     * in half the crowds each robot is placed and then drawn towards the centre until it is
     * about to touch another, so the crowd is jammed.
     */
    private static Crowd crowd(long seed, int n) {
        RandomSource random = RandomSource.seeded(seed);
        Crowd crowd = new Crowd(n);
        double patchMm = Math.min(SIDE_MM, 450 * Math.sqrt(n) + 700);
        double patchX = random.nextDouble() * (SIDE_MM - patchMm);
        double patchY = random.nextDouble() * (SIDE_MM - patchMm);
        double[] centre = {patchX + patchMm / 2, patchY + patchMm / 2, 800};
        boolean jammed = random.nextDouble() < 0.5;
        for (int i = 0; i < n; i++) {
            boolean aerial = random.nextDouble() < 0.3;
            crowd.dims[i] = aerial ? 3 : 2;
            crowd.radiusMm[i] = aerial ? DRONE_MM : CREATE_MM;
            crowd.movable[i] = random.nextDouble() < 0.9;
            double r = crowd.radiusMm[i];
            for (int attempt = 0; ; attempt++) {
                double[] p = {patchX + r + random.nextDouble() * (patchMm - 2 * r),
                        patchY + r + random.nextDouble() * (patchMm - 2 * r), aerial ? r + random.nextDouble() * 1500 : 0};
                if (random.nextDouble() < 0.02) {
                    crowd.before[i] = p;
                    break;
                }
                if (clear(crowd, i, p)) {
                    double[] towards = {centre[0] - p[0], centre[1] - p[1], aerial ? centre[2] - p[2] : 0};
                    for (int k = 1; jammed && k <= 100; k++) {
                        double[] closer = {p[0] + towards[0] / 100, p[1] + towards[1] / 100, p[2] + towards[2] / 100};
                        if (!clear(crowd, i, closer)) {
                            break;
                        }
                        p = closer;
                    }
                    crowd.before[i] = p;
                    break;
                }
                if (attempt > 200) {
                    // The patch is full: this one is placed overlapping.
                    crowd.before[i] = p;
                    break;
                }
            }
        }
        for (int i = 0; i < n; i++) {
            double[] p = crowd.before[i];
            double[] q = p.clone();
            if (crowd.movable[i]) {
                double stepMm = random.nextDouble() * 40;
                double dx;
                double dy;
                double dz;
                if (random.nextDouble() < 0.7) {
                    dx = centre[0] - p[0];
                    dy = centre[1] - p[1];
                    dz = centre[2] - p[2];
                } else {
                    dx = random.nextGaussian();
                    dy = random.nextGaussian();
                    dz = random.nextGaussian();
                }
                if (crowd.dims[i] == 2) {
                    dz = 0;
                }
                double length = Math.sqrt(dx * dx + dy * dy + dz * dz);
                // A robot drawn all the way to the centre has no way to it left: it stays (a step of
                // length 0 would divide by 0 and put it at NaN, a place no plant makes).
                q = length == 0 ? p.clone()
                        : new double[] {p[0] + stepMm * dx / length, p[1] + stepMm * dy / length, p[2] + stepMm * dz / length};
                // The world stops a robot at a wall before contact between robots is resolved.
                if (crowd.blocked(i, q[0], q[1], q[2])) {
                    q = p.clone();
                }
            }
            crowd.after[i] = q;
        }
        return crowd;
    }

    /** True if robot i at p overlaps none of the robots placed before it. */
    private static boolean clear(Crowd crowd, int i, double[] p) {
        for (int j = 0; j < i; j++) {
            double reach = crowd.radiusMm[i] + crowd.radiusMm[j];
            if (crowd.distance(p, crowd.before[j], crowd.dims[i] == 3 || crowd.dims[j] == 3) < reach) {
                return false;
            }
        }
        return true;
    }

    /** A step of the crowd resolved: the solver, and where each robot ends. */
    private record Solved(ContactSolver solver, double[][] at) {
        double x(int i) {
            return at[i][0];
        }
    }

    private static Solved solve(Crowd crowd, List<int[]> touches) {
        int n = crowd.n;
        double[] px = new double[n];
        double[] py = new double[n];
        double[] pz = new double[n];
        double[] x = new double[n];
        double[] y = new double[n];
        double[] z = new double[n];
        boolean[] present = new boolean[n];
        for (int i = 0; i < n; i++) {
            px[i] = crowd.before[i][0];
            py[i] = crowd.before[i][1];
            pz[i] = crowd.before[i][2];
            x[i] = crowd.after[i][0];
            y[i] = crowd.after[i][1];
            z[i] = crowd.after[i][2];
            present[i] = true;
        }
        SpatialGrid grid = new SpatialGrid(0, 0, SIDE_MM, SIDE_MM, 2 * DRONE_MM, n);
        grid.rebuild(x, y, present, n);
        ContactSolver solver = new ContactSolver(crowd.radiusMm, crowd.dims, DRONE_MM, grid, crowd::blocked,
                (robot, other) -> touches.add(new int[] {robot, other}), px, py, pz, x, y, z, crowd.movable);
        solver.solve();
        double[][] at = new double[n][];
        for (int i = 0; i < n; i++) {
            at[i] = new double[] {x[i], y[i], z[i]};
        }
        return new Solved(solver, at);
    }

    @Property(tries = 500)
    void noStepEndsWithTwoRobotsOverlappingMoreThanBefore(@ForAll long seed, @ForAll @IntRange(min = 2, max = 120) int n) {
        Crowd crowd = crowd(seed, n);
        List<int[]> touches = new ArrayList<>();
        Solved solved = solve(crowd, touches);
        ContactSolver solver = solved.solver();
        boolean heldBack = false;
        boolean slid = false;
        for (int i = 0; i < n; i++) {
            heldBack |= solver.heldBack(i);
            slid |= solver.adjusted(i) && !solver.heldBack(i);
        }
        Statistics.label("held back").collect(heldBack);
        Statistics.label("slid").collect(slid);
        // The crowds are dense enough that most steps need contact, so the property is not vacuous.
        Statistics.label("held back").coverage(coverage -> coverage.check(true).percentage(p -> p > 40));
        Statistics.label("slid").coverage(coverage -> coverage.check(true).percentage(p -> p > 50));
        for (int i = 0; i < n; i++) {
            double[] p = crowd.before[i];
            double[] q = crowd.after[i];
            double[] f = solved.at()[i];
            if (!solver.adjusted(i)) {
                assertThat(f).as("robot %d, not adjusted, stays where its plant put it", i).containsExactly(q);
            }
            if (!crowd.movable[i]) {
                assertThat(f).as("crashed robot %d", i).containsExactly(p);
            }
            if (solver.heldBack(i)) {
                assertThat(f).as("robot %d held back", i).containsExactly(p);
            }
            assertThat(crowd.blocked(i, f[0], f[1], f[2])).as("robot %d pushed into a wall", i).isFalse();
            if (crowd.dims[i] == 2) {
                assertThat(f[2]).as("ground robot %d keeps to the ground", i).isEqualTo(q[2]);
            }
            double[] step = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
            double along = (f[0] - p[0]) * step[0] + (f[1] - p[1]) * step[1] + (f[2] - p[2]) * step[2];
            assertThat(along).as("robot %d moved back against its motion", i).isGreaterThanOrEqualTo(-ROUNDING_MM);
            double stepMm = Math.sqrt(step[0] * step[0] + step[1] * step[1] + step[2] * step[2]);
            assertThat(Math.hypot(f[0] - q[0], f[1] - q[1])).as("robot %d moved no farther than reported", i)
                    .isLessThanOrEqualTo(solver.largestAdjustmentMm() + ROUNDING_MM);
            assertThat(crowd.distance(f, q, true)).as("robot %d ends within three times its step of its plant's", i)
                    .isLessThanOrEqualTo(3 * stepMm + ROUNDING_MM);
            for (int j = i + 1; j < n; j++) {
                boolean spatial = crowd.dims[i] == 3 || crowd.dims[j] == 3;
                double reach = crowd.radiusMm[i] + crowd.radiusMm[j];
                double overlapBefore = reach - crowd.distance(p, crowd.before[j], spatial);
                double overlapAfter = reach - crowd.distance(f, solved.at()[j], spatial);
                assertThat(overlapAfter).as("robots %d and %d", i, j)
                        .isLessThanOrEqualTo(Math.max(ContactSolver.SLACK_MM, overlapBefore) + ROUNDING_MM);
            }
        }
        for (int[] touch : touches) {
            assertThat(touch[0]).isNotEqualTo(touch[1]);
        }
        java.util.Set<Integer> listed = new java.util.HashSet<>();
        for (int k = 0; k < solver.adjustedCount(); k++) {
            listed.add(solver.adjustedRobot(k));
        }
        for (int i = 0; i < n; i++) {
            assertThat(listed.contains(i)).as("robot %d listed as adjusted", i).isEqualTo(solver.adjusted(i));
        }
    }

    @Property(tries = 100)
    void robotsPlacedOverlappingAreMovedApartWhenOneMovesAlongTheOther(@ForAll @IntRange(min = 1, max = 160) int overlapMm,
                                                                      @ForAll @IntRange(min = 1, max = 20) int stepMm) {
        Crowd crowd = new Crowd(2);
        for (int i = 0; i < 2; i++) {
            crowd.radiusMm[i] = CREATE_MM;
            crowd.dims[i] = 2;
            crowd.movable[i] = true;
        }
        double apart = 2 * CREATE_MM - overlapMm;
        crowd.before[0] = new double[] {2000, 2000, 0};
        crowd.before[1] = new double[] {2000 + apart, 2000, 0};
        crowd.after[0] = crowd.before[0].clone();
        // Robot 1 drives along robot 0, at right angles to the line of their centres.
        crowd.after[1] = new double[] {2000 + apart, 2000 + stepMm, 0};
        Solved solved = solve(crowd, new ArrayList<>());
        double after = crowd.distance(solved.at()[0], solved.at()[1], false);
        assertThat(after).as("the two are pushed apart by up to the step").isGreaterThan(apart)
                .isCloseTo(Math.hypot(apart + Math.min(overlapMm, stepMm), stepMm), org.assertj.core.data.Offset.offset(1e-6));
        assertThat(solved.x(0)).as("the robot that stood still is not moved").isEqualTo(2000);
    }

    @Test
    void twoRobotsHeadOnStopWhereTheyWereAndGlancingOnesSlide() {
        Crowd crowd = new Crowd(2);
        for (int i = 0; i < 2; i++) {
            crowd.radiusMm[i] = CREATE_MM;
            crowd.dims[i] = 2;
            crowd.movable[i] = true;
        }
        crowd.before[0] = new double[] {2000, 2000, 0};
        crowd.before[1] = new double[] {2332, 2000, 0};
        crowd.after[0] = new double[] {2005, 2000, 0};
        crowd.after[1] = new double[] {2327, 2003, 0};
        List<int[]> touches = new ArrayList<>();
        Solved solved = solve(crowd, touches);
        assertThat(solved.at()[0]).containsExactly(2000, 2000, 0);
        assertThat(solved.at()[1]).as("robot 1 keeps the part of its step along robot 0")
                .containsExactly(2332, 2003, 0);
        assertThat(touches).extracting(t -> t[0] + "-" + t[1]).contains("0-1", "1-0");
    }

    /**
     * A queue of robots nose to tail behind a crashed one, all stepping forward: each learns it
     * is blocked only once the one ahead is, one pass at a time, so the queue is longer than the
     * pass limit allows; past it, robots in conflict are held where they were until none is.
     */
    @Test
    void aQueueLongerThanThePassLimitIsHeldBackWhole() {
        int n = 3 * ContactSolver.MAX_PASSES;
        Crowd crowd = new Crowd(n);
        for (int i = 0; i < n; i++) {
            crowd.radiusMm[i] = CREATE_MM;
            crowd.dims[i] = 2;
            crowd.movable[i] = i < n - 1;
            crowd.before[i] = new double[] {200 + i * (2 * CREATE_MM + 0.5), 2000, 0};
            crowd.after[i] = crowd.movable[i] ? new double[] {crowd.before[i][0] + 5, 2000, 0} : crowd.before[i].clone();
        }
        Solved solved = solve(crowd, new ArrayList<>());
        assertThat(solved.solver().passes()).isGreaterThan(ContactSolver.MAX_PASSES);
        for (int i = 0; i < n - 1; i++) {
            double gap = solved.x(i + 1) - solved.x(i) - 2 * CREATE_MM;
            assertThat(gap).as("gap ahead of robot %d", i).isGreaterThanOrEqualTo(-ContactSolver.SLACK_MM);
        }
        assertThat(solved.x(n - 2)).as("the robot behind the crashed one").isEqualTo(crowd.before[n - 2][0]);
    }
}
