package org.starl.platforms.ardrone2;

import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.LongRange;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;

/**
 * Model and tracker in closed loop (no planner, no controller), WPILib style: from random
 * starts, landed or hovering, to random way-points up to 4 m away in the paper's world, in
 * still air and in wind up to the design wind. The drone must be within q_d for d_t before
 * {@link #REACH_LIMIT_S}, stay within q_d afterwards, and never overshoot by more than
 * {@link #MAX_OVERSHOOT_MM}.
 */
class ClosedLoopTrackingTest {
    /** Take-off (about 3.2 s), 4 m at 1 m/s and settling fit well inside this. */
    static final double REACH_LIMIT_S = 12;
    /** After reaching, the drone keeps holding this long, within q_d. */
    static final double HOLD_S = 10;
    static final double QD_MM = ArDrone2.PARAMETERS.qdMm();
    static final double DT_S = ArDrone2.PARAMETERS.dtS();
    /**
     * Bound on the overshoot past the target, along the approach from where the tracker took
     * control. Measured (docs/platforms.md): at most 8 mm in still air, 74 mm in the design
     * wind once the integral has learnt it, 142 mm on the first leg after a take-off in it;
     * this property once found 209 mm (a 500 mm leg right after take-off in a strong gust),
     * so the bound leaves room for the gusts' tail.
     */
    static final double MAX_OVERSHOOT_MM = 250;

    @Property(tries = 60)
    void reachesRandomWaypointsAndHoldsThemInWindUpToTheDesignWind(
            @ForAll @DoubleRange(min = 400, max = 4600) double startX, @ForAll @DoubleRange(min = 400, max = 2600) double startY,
            @ForAll boolean startLanded, @ForAll @DoubleRange(min = 500, max = 2500) double startZ,
            @ForAll @DoubleRange(min = -3.14, max = 3.14) double heading,
            @ForAll @DoubleRange(min = 0, max = 1) double windShare, @ForAll @DoubleRange(min = -3.14, max = 3.14) double windDirection,
            @ForAll @LongRange(min = 1, max = 1_000_000) long seed) {
        RandomSource random = RandomSource.seeded(seed);
        ItemPosition start = new ItemPosition(startX, startY, startLanded ? 0 : startZ);
        ItemPosition target = randomTargetWithin4m(start, random);
        GustWind wind = new GustWind(windShare * ArDrone2.DESIGN_WIND_MEAN_MM_PER_S, windDirection,
                windShare * ArDrone2.DESIGN_GUST_SIGMA_MM_PER_S, random.split());
        Flight flight = new Flight(Pose.of(start.x(), start.y(), start.z(), heading), wind, seed);
        flight.goTo(target);

        double reachedAt = -1;
        double insideSince = -1;
        double overshoot = 0;
        // The overshoot is the tracker's: measured along the approach from where it took control (after any take-off).
        ItemPosition from = null;
        while (reachedAt < 0 && flight.timeS() < REACH_LIMIT_S) {
            flight.tick();
            ItemPosition p = flight.position();
            if (from == null && flight.model.flightState().acceptsFlightCommands()) {
                from = p;
            }
            if (from != null && from.distance(target) > 1) {
                double ux = target.x() - from.x();
                double uy = target.y() - from.y();
                double uz = target.z() - from.z();
                double length = Math.sqrt(ux * ux + uy * uy + uz * uz);
                overshoot = Math.max(overshoot,
                        ((p.x() - target.x()) * ux + (p.y() - target.y()) * uy + (p.z() - target.z()) * uz) / length);
            }
            if (p.distance(target) <= QD_MM) {
                if (insideSince < 0) {
                    insideSince = flight.timeS();
                }
                if (flight.timeS() - insideSince >= DT_S) {
                    reachedAt = flight.timeS();
                }
            } else {
                insideSince = -1;
            }
        }
        assertThat(reachedAt).as("within q_d for d_t before %s s, from %s to %s", REACH_LIMIT_S, start, target)
                .isPositive();
        double worst = 0;
        double end = flight.timeS() + HOLD_S;
        while (flight.timeS() < end) {
            flight.tick();
            worst = Math.max(worst, flight.position().distance(target));
        }
        assertThat(worst).as("holds within q_d").isLessThanOrEqualTo(QD_MM);
        assertThat(overshoot).as("overshoot along the approach").isLessThanOrEqualTo(MAX_OVERSHOOT_MM);
    }

    static ItemPosition randomTargetWithin4m(ItemPosition start, RandomSource random) {
        while (true) {
            ItemPosition target = new ItemPosition(random.nextDouble(400, 4600), random.nextDouble(400, 2600),
                    random.nextDouble(500, 2500));
            if (target.distance(start) <= 4000) {
                return target;
            }
        }
    }
}
