package org.starl.runtime.avoid;

import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;

class ReciprocalAvoidanceTest {
    private static final double RADIUS_MM = 200;
    private static final double SPEED_MM_PER_S = 400;
    private static final double HORIZON_S = 2;
    private static final double STEP_S = 0.05;

    /**
     * Discs that each follow the velocity ORCA gives them, exactly, never overlap: the
     * algorithm's guarantee, on random crowds heading for random goals.
     */
    @Property(tries = 60)
    void discsThatFollowTheirOrcaVelocitiesNeverOverlap(@ForAll @IntRange(min = 2, max = 10) int n,
                                                         @ForAll long seed) {
        RandomSource random = RandomSource.seeded(seed);
        double[][] p = new double[n][2];
        double[][] goal = new double[n][2];
        for (int i = 0; i < n; i++) {
            p[i] = freeSpot(p, i, random);
            goal[i] = new double[] {random.nextDouble(0, 4000), random.nextDouble(0, 4000)};
        }
        double[][] v = new double[n][2];
        ReciprocalAvoidance orca = new ReciprocalAvoidance();
        double closest = Double.POSITIVE_INFINITY;
        for (int step = 0; step < 400; step++) {
            double[][] next = new double[n][2];
            for (int i = 0; i < n; i++) {
                orca.begin(p[i][0], p[i][1], v[i][0], v[i][1], RADIUS_MM);
                for (int j = 0; j < n; j++) {
                    if (j != i) {
                        orca.addNeighbour(p[j][0], p[j][1], v[j][0], v[j][1], RADIUS_MM, 0.5, HORIZON_S, STEP_S, 0);
                    }
                }
                double[] preferred = towards(p[i], goal[i]);
                orca.solve(preferred[0], preferred[1], SPEED_MM_PER_S);
                next[i] = new double[] {orca.velocityX(), orca.velocityY()};
                assertThat(Math.hypot(next[i][0], next[i][1])).isLessThanOrEqualTo(SPEED_MM_PER_S + 1e-6);
            }
            for (int i = 0; i < n; i++) {
                v[i] = next[i];
                p[i][0] += v[i][0] * STEP_S;
                p[i][1] += v[i][1] * STEP_S;
            }
            for (int i = 0; i < n; i++) {
                for (int j = i + 1; j < n; j++) {
                    closest = Math.min(closest, Math.hypot(p[i][0] - p[j][0], p[i][1] - p[j][1]) - 2 * RADIUS_MM);
                }
            }
        }
        assertThat(closest).as("smallest gap between two discs, mm").isGreaterThan(-1.0);
    }

    @Test
    void aHeadOnPairTurnsAsideBeforeItMeets() {
        ReciprocalAvoidance orca = new ReciprocalAvoidance();
        // Two robots 1.5 m apart, closing at 800 mm/s: they would touch within 1.4 s.
        orca.begin(0, 0, 400, 0, RADIUS_MM);
        orca.addNeighbour(1500, 0, -400, 0, RADIUS_MM, 0.5, HORIZON_S, STEP_S, 0);
        assertThat(orca.permitsAmongNeighbours(400, 0, 1)).isFalse();
        assertThat(orca.solve(400, 0, SPEED_MM_PER_S)).isTrue();
        assertThat(Math.abs(orca.velocityY())).as("sideways").isGreaterThan(10);
        assertThat(orca.permitsAmongNeighbours(orca.velocityX(), orca.velocityY(), 1e-6)).isTrue();
    }

    @Test
    void robotsThatWillNotMeetKeepTheirPreferredVelocity() {
        ReciprocalAvoidance orca = new ReciprocalAvoidance();
        orca.begin(0, 0, 400, 0, RADIUS_MM);
        // Beside it, 1 m away, going the same way.
        orca.addNeighbour(0, 1000, 400, 0, RADIUS_MM, 0.5, HORIZON_S, STEP_S, 0);
        assertThat(orca.permitsAmongNeighbours(400, 0, 1)).isTrue();
        orca.solve(400, 0, SPEED_MM_PER_S);
        assertThat(orca.velocityX()).isCloseTo(400, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(orca.velocityY()).isCloseTo(0, org.assertj.core.data.Offset.offset(1e-9));
    }

    /** A robot between a wall and a robot that pushes towards it is never sent faster into the wall than allowed. */
    @Property(tries = 200)
    void anObstacleIsAHardConstraintEvenWhenTheNeighboursCannotBeSatisfied(
            @ForAll @IntRange(min = -300, max = 300) int spareMm, @ForAll @IntRange(min = 0, max = 400) int pushMmPerS) {
        ReciprocalAvoidance orca = new ReciprocalAvoidance();
        // The wall is below the robot (normal +y); a neighbour overlapping it from above drives down.
        orca.begin(0, 0, 0, 0, RADIUS_MM);
        orca.addObstacle(0, 1, spareMm, 1.0);
        orca.addNeighbour(0, 300, 0, -pushMmPerS, RADIUS_MM, 0.5, HORIZON_S, STEP_S, 0);
        orca.solve(0, -SPEED_MM_PER_S, SPEED_MM_PER_S);
        // normal . v >= -spare / horizon
        assertThat(orca.velocityY()).isGreaterThanOrEqualTo(-spareMm / 1.0 - 1e-6);
    }

    @Test
    void robotsOnTopOfEachOtherPartAlongTheTieDirection() {
        ReciprocalAvoidance a = new ReciprocalAvoidance();
        a.begin(0, 0, 0, 0, RADIUS_MM);
        a.addNeighbour(0, 0, 0, 0, RADIUS_MM, 0.5, HORIZON_S, STEP_S, 0);
        a.solve(0, 0, SPEED_MM_PER_S);
        ReciprocalAvoidance b = new ReciprocalAvoidance();
        b.begin(0, 0, 0, 0, RADIUS_MM);
        b.addNeighbour(0, 0, 0, 0, RADIUS_MM, 0.5, HORIZON_S, STEP_S, Math.PI);
        b.solve(0, 0, SPEED_MM_PER_S);
        assertThat(Math.hypot(a.velocityX(), a.velocityY())).isGreaterThan(100);
        // Opposite ways.
        assertThat(a.velocityX() * b.velocityX() + a.velocityY() * b.velocityY()).isNegative();
    }

    private static double[] towards(double[] from, double[] to) {
        double dx = to[0] - from[0];
        double dy = to[1] - from[1];
        double d = Math.hypot(dx, dy);
        double speed = Math.min(SPEED_MM_PER_S, 1.5 * d);
        return d == 0 ? new double[2] : new double[] {dx / d * speed, dy / d * speed};
    }

    private static double[] freeSpot(double[][] placed, int count, RandomSource random) {
        while (true) {
            double[] candidate = {random.nextDouble(0, 4000), random.nextDouble(0, 4000)};
            boolean free = true;
            for (int i = 0; i < count; i++) {
                free &= Math.hypot(candidate[0] - placed[i][0], candidate[1] - placed[i][1]) > 2 * RADIUS_MM + 50;
            }
            if (free) {
                return candidate;
            }
        }
    }
}
