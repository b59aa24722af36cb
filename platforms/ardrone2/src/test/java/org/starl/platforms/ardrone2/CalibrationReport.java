package org.starl.platforms.ardrone2;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;

/**
 * The measurements behind the platform's parameters (docs/platforms.md): not a test, a tool.
 * Run with the test class path: {@code java ... org.starl.platforms.ardrone2.CalibrationReport [windMm gustMm]}.
 */
public final class CalibrationReport {
    private CalibrationReport() {
    }

    public static void main(String[] args) {
        double wind = args.length > 0 ? Double.parseDouble(args[0]) : ArDrone2.DESIGN_WIND_MEAN_MM_PER_S;
        double gust = args.length > 1 ? Double.parseDouble(args[1]) : ArDrone2.DESIGN_GUST_SIGMA_MM_PER_S;
        takeOff();
        legs("still air", 0, 0, 200);
        legs(String.format(Locale.ROOT, "wind %.0f + gusts %.0f", wind, gust), wind, gust, 200);
        hold(wind, gust, 40);
        firstLegs(wind, gust, 200);
        wallTour("still air", 0, 0, 20);
        wallTour(String.format(Locale.ROOT, "wind %.0f + gusts %.0f", wind, gust), wind, gust, 20);
    }

    /**
     * The paper's wall tour with the runtime's controller, over {@code seeds} seeds: the time
     * from each call to {@code done}, and the overshoot past each point along the approach
     * (the direction from where the drone was 1 s before it first came within q_d; from then on).
     */
    static void wallTour(String label, double wind, double gust, int seeds) {
        List<List<Double>> times = new ArrayList<>();
        List<List<Double>> overshoots = new ArrayList<>();
        for (int leg = 0; leg < WallTourTest.TOUR.length; leg++) {
            times.add(new ArrayList<>());
            overshoots.add(new ArrayList<>());
        }
        int failedRuns = 0;
        RandomSource random = RandomSource.seeded(99);
        for (int seed = 1; seed <= seeds; seed++) {
            DroneClosedLoop loop = new DroneClosedLoop(WallTourTest.START, seed);
            loop.wind(new GustWind(wind, random.nextDouble(-Math.PI, Math.PI), gust, random.split()));
            boolean failed = false;
            for (int leg = 0; leg < WallTourTest.TOUR.length && !failed; leg++) {
                ItemPosition target = WallTourTest.TOUR[leg];
                loop.doReachAvoid(target, WallTourTest.WALL);
                double called = loop.timeS();
                List<ItemPosition> track = new ArrayList<>();
                double firstInside = -1;
                while (loop.timeS() - called < 40 && !loop.holder.flags().done() && !loop.holder.flags().failed()
                        && loop.holder.flags().active()) {
                    loop.runFor(0.01);
                    track.add(loop.plant.pose().position());
                    if (firstInside < 0 && loop.plant.pose().position().distance(target) <= loop.parameters.qdMm()) {
                        firstInside = track.size() - 1;
                    }
                }
                if (!loop.holder.flags().done()) {
                    failed = true;
                    break;
                }
                times.get(leg).add(loop.timeS() - called);
                int approachFrom = (int) Math.max(0, firstInside - 100);
                ItemPosition before = track.get(approachFrom);
                double ux = target.x() - before.x();
                double uy = target.y() - before.y();
                double uz = target.z() - before.z();
                double length = Math.max(1e-9, Math.sqrt(ux * ux + uy * uy + uz * uz));
                double past = 0;
                for (ItemPosition p : track.subList(approachFrom, track.size())) {
                    past = Math.max(past, ((p.x() - target.x()) * ux + (p.y() - target.y()) * uy
                            + (p.z() - target.z()) * uz) / length);
                }
                overshoots.get(leg).add(past);
            }
            failedRuns += failed ? 1 : 0;
        }
        System.out.println("wall tour, " + label + ", " + seeds + " seeds, start " + WallTourTest.START.position()
                + " landed; " + failedRuns + " runs did not finish:");
        String[] names = {"A", "B", "C", "D"};
        for (int leg = 0; leg < names.length; leg++) {
            List<Double> t = new ArrayList<>(times.get(leg));
            Collections.sort(t);
            System.out.printf(Locale.ROOT, "  to %s: median %.1f s (min %.1f, max %.1f); largest overshoot %.0f mm%n",
                    names[leg], at(t, 0.5), t.get(0), t.get(t.size() - 1), Collections.max(overshoots.get(leg)));
        }
    }

    static void takeOff() {
        Flight flight = flight(Pose.of(1000, 1000, 0, 0), GustWind.calm(), 1);
        flight.goTo(new ItemPosition(1000, 1000, 1000));
        double hoveringAt = -1;
        double within50 = -1;
        while (flight.timeS() < 20 && (within50 < 0 || hoveringAt < 0)) {
            flight.tick();
            if (hoveringAt < 0 && flight.model.flightState().acceptsFlightCommands()) {
                hoveringAt = flight.timeS();
            }
            if (flight.position().distance(new ItemPosition(1000, 1000, 1000)) < 50) {
                within50 = flight.timeS();
            }
        }
        System.out.printf(Locale.ROOT, "take-off: hovering after %.2f s, within 50 mm of (1000,1000,1000) after %.2f s%n",
                hoveringAt, within50);
        RandomSource random = RandomSource.seeded(3);
        List<Double> drifts = new ArrayList<>();
        for (int run = 0; run < 100; run++) {
            GustWind air = new GustWind(ArDrone2.DESIGN_WIND_MEAN_MM_PER_S, random.nextDouble(-Math.PI, Math.PI),
                    ArDrone2.DESIGN_GUST_SIGMA_MM_PER_S, random.split());
            Flight windy = flight(Pose.of(1000, 1000, 0, 0), air, run);
            windy.goTo(new ItemPosition(1000, 1000, 1000));
            while (!windy.model.flightState().acceptsFlightCommands()) {
                windy.tick();
            }
            drifts.add(windy.position().planarDistance(ItemPosition.of(1000, 1000)));
        }
        print("take-off drift in the design wind, mm", drifts);
    }

    /** Random legs in the paper's world from hovering starts: arrival, overshoot, settling. */
    static void legs(String label, double wind, double gust, int count) {
        RandomSource random = RandomSource.seeded(42);
        List<Double> overshoots = new ArrayList<>();
        List<Double> arrive150 = new ArrayList<>();
        List<Double> arrive100 = new ArrayList<>();
        List<Double> maxAfterEntry = new ArrayList<>();
        List<Double> lateralMax = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            ItemPosition start = new ItemPosition(random.nextDouble(400, 4600), random.nextDouble(400, 2600),
                    random.nextDouble(500, 2500));
            ItemPosition target;
            do {
                target = new ItemPosition(random.nextDouble(400, 4600), random.nextDouble(400, 2600),
                        random.nextDouble(500, 2500));
            } while (start.distance(target) > 4000 || start.distance(target) < 300);
            GustWind air = new GustWind(wind, random.nextDouble(-Math.PI, Math.PI), gust, random.split());
            Flight flight = flight(Pose.of(start.x(), start.y(), start.z(), random.nextDouble(-3, 3)), air, random.nextLong());
            // Let the integral learn the wind while hovering at the start, as it would have on the previous leg.
            flight.goTo(start);
            flight.runFor(10);
            start = flight.position();
            flight.goTo(target);
            double ux = target.x() - start.x();
            double uy = target.y() - start.y();
            double uz = target.z() - start.z();
            double length = Math.sqrt(ux * ux + uy * uy + uz * uz);
            ux /= length;
            uy /= length;
            uz /= length;
            double overshoot = 0;
            double first150 = -1;
            double first100 = -1;
            double worstAfter = 0;
            double lateral = 0;
            double t0 = flight.timeS();
            while (flight.timeS() - t0 < 25) {
                flight.tick();
                ItemPosition p = flight.position();
                double ex = p.x() - target.x();
                double ey = p.y() - target.y();
                double ez = p.z() - target.z();
                overshoot = Math.max(overshoot, ex * ux + ey * uy + ez * uz);
                double error = Math.sqrt(ex * ex + ey * ey + ez * ez);
                double sx = p.x() - start.x();
                double sy = p.y() - start.y();
                double sz = p.z() - start.z();
                double along = sx * ux + sy * uy + sz * uz;
                lateral = Math.max(lateral, Math.sqrt(Math.max(0, sx * sx + sy * sy + sz * sz - along * along)));
                if (first150 < 0 && error <= 150) {
                    first150 = flight.timeS() - t0;
                }
                if (first100 < 0 && error <= 100) {
                    first100 = flight.timeS() - t0;
                }
                if (first150 >= 0) {
                    worstAfter = Math.max(worstAfter, error);
                }
            }
            overshoots.add(overshoot);
            arrive150.add(first150 < 0 ? 99 : first150);
            arrive100.add(first100 < 0 ? 99 : first100);
            maxAfterEntry.add(worstAfter);
            lateralMax.add(lateral);
        }
        System.out.println("legs, " + label + ", " + count + " legs of 300..4000 mm:");
        print("  overshoot past the target, mm", overshoots);
        print("  first within 150 mm, s", arrive150);
        print("  first within 100 mm, s", arrive100);
        print("  largest error after first within 150 mm, mm", maxAfterEntry);
        print("  largest distance from the straight leg, mm", lateralMax);
    }

    /** From landed starts in wind: take-off, then the first leg, with the integral still empty. */
    static void firstLegs(double wind, double gust, int count) {
        RandomSource random = RandomSource.seeded(77);
        List<Double> overshoots = new ArrayList<>();
        List<Double> reached = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            ItemPosition start = new ItemPosition(random.nextDouble(400, 4600), random.nextDouble(400, 2600), 0);
            ItemPosition target = ClosedLoopTrackingTest.randomTargetWithin4m(start, random);
            GustWind air = new GustWind(wind, random.nextDouble(-Math.PI, Math.PI), gust, random.split());
            Flight flight = flight(Pose.of(start.x(), start.y(), 0, random.nextDouble(-3, 3)), air, random.nextLong());
            flight.goTo(target);
            ItemPosition from = null;
            double overshoot = 0;
            double first = -1;
            while (flight.timeS() < 20) {
                flight.tick();
                ItemPosition p = flight.position();
                if (from == null && flight.model.flightState().acceptsFlightCommands()) {
                    from = p;
                }
                if (from != null) {
                    double ux = target.x() - from.x();
                    double uy = target.y() - from.y();
                    double uz = target.z() - from.z();
                    double length = Math.max(1, Math.sqrt(ux * ux + uy * uy + uz * uz));
                    overshoot = Math.max(overshoot, ((p.x() - target.x()) * ux + (p.y() - target.y()) * uy
                            + (p.z() - target.z()) * uz) / length);
                }
                if (first < 0 && p.distance(target) <= 150) {
                    first = flight.timeS();
                }
            }
            overshoots.add(overshoot);
            reached.add(first < 0 ? 99 : first);
        }
        System.out.printf(Locale.ROOT, "first legs from landed starts, wind %.0f + gusts %.0f, %d legs:%n", wind, gust,
                count);
        print("  overshoot past the target after take-off, mm", overshoots);
        print("  first within 150 mm (take-off included), s", reached);
    }

    /** Holding a target in wind: the distribution of the error. */
    static void hold(double wind, double gust, int runs) {
        RandomSource random = RandomSource.seeded(7);
        List<Double> errors = new ArrayList<>();
        List<Double> worst = new ArrayList<>();
        for (int run = 0; run < runs; run++) {
            ItemPosition target = new ItemPosition(2500, 1500, 1000);
            GustWind air = new GustWind(wind, random.nextDouble(-Math.PI, Math.PI), gust, random.split());
            Flight flight = flight(Pose.of(2500, 1500, 1000, 0), air, random.nextLong());
            flight.goTo(target);
            flight.runFor(20);
            double runWorst = 0;
            for (int i = 0; i < 6000; i++) {
                flight.tick();
                double e = flight.position().distance(target);
                if (i % 10 == 0) {
                    errors.add(e);
                }
                runWorst = Math.max(runWorst, e);
            }
            worst.add(runWorst);
        }
        System.out.printf(Locale.ROOT, "hold at target, wind %.0f + gusts %.0f mm/s, %d runs of 60 s:%n", wind, gust,
                runs);
        print("  error, mm (sampled every 0.1 s)", errors);
        print("  worst error per run, mm", worst);
    }

    static Flight flight(Pose start, GustWind air, long seed) {
        String text = System.getProperty("gains");
        TrackerGains gains = text == null ? TrackerGains.DEFAULT : TrackerGains.parse(text);
        Airframe nominal = Airframe.AR_DRONE_2_INDOOR_HULL;
        double tau = Double.parseDouble(System.getProperty("tauAtt", "" + nominal.attitudeTimeConstantS()));
        Airframe airframe = new Airframe(nominal.massKg(), nominal.horizontalDragKgPerS(), nominal.verticalDragKgPerS(),
                tau, nominal.yawRateTimeConstantS(), nominal.verticalSpeedTimeConstantS(), nominal.hoverSpeedGainPerS(),
                nominal.spinUpS(), nominal.takeOffAltitudeMm(), nominal.takeOffClimbGainPerS(),
                nominal.landingSpeedMmPerS(), nominal.accelerationNoiseMmPerS2());
        return new Flight(ArDrone2.PARAMETERS, new DroneModel(airframe, DroneLimits.INDOOR, start), gains, air, seed)
                .withFixNoise(Double.parseDouble(System.getProperty("fixNoise", "0")));
    }

    static void print(String label, List<Double> values) {
        List<Double> sorted = new ArrayList<>(values);
        Collections.sort(sorted);
        System.out.printf(Locale.ROOT, "%s: median %.1f, p90 %.1f, p99 %.1f, max %.1f%n", label, at(sorted, 0.5),
                at(sorted, 0.9), at(sorted, 0.99), sorted.get(sorted.size() - 1));
    }

    static double at(List<Double> sorted, double q) {
        return sorted.get(Math.min(sorted.size() - 1, (int) Math.floor(q * sorted.size())));
    }
}
