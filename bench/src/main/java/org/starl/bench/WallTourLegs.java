package org.starl.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;
import org.starl.runtime.geom.ItemPosition;
import org.starl.sim.check.Trace;

/**
 * Cuts one robot's trace of a tour into legs and measures each: the time from the leg's
 * {@code doReachAvoid} call to the first {@code done} after it, and the overshoot past the
 * leg's target along the approach.
 *
 * <p>A leg is the run of consecutive calls whose target is the tour's next point, so the app's
 * retries of a failed leg stay in that leg: its time runs from its first call, and only a
 * {@code done} after its latest call counts. Distances are planar for a ground robot
 * ({@code dims} 2), in space for an aerial one, as q_d is.
 */
final class WallTourLegs {
    /** How long before first coming within q_d the approach direction is taken from. */
    static final double APPROACH_LOOKBACK_S = 1.0;
    private static final double SAME_POINT_MM = 1e-6;

    private WallTourLegs() {
    }

    /**
     * One leg of a tour.
     *
     * @param target      the point the leg goes to
     * @param timeS       call to {@code done} in simulated seconds (d_t included); empty if never done
     * @param overshootMm the largest distance past the target along the approach, from the first
     *                    position within q_d until the next leg's call; 0 if never past or never within q_d
     * @param calls       how many {@code doReachAvoid} calls the leg took (1 without retries)
     */
    record Leg(ItemPosition target, OptionalDouble timeS, double overshootMm, int calls) {
        boolean done() {
            return timeS.isPresent();
        }
    }

    /**
     * The legs of {@code robot}'s trace of {@code tour}, one per point of the tour, in order;
     * a point the robot never set out for is a leg with no calls, not done.
     *
     * @throws IllegalArgumentException if the robot calls {@code doReachAvoid} for a point that
     *                                  is neither its current leg's nor the next one's
     */
    static List<Leg> of(Trace.RobotTrace robot, List<ItemPosition> tour) {
        List<Trace.Event> events = robot.events();
        List<Integer> starts = new ArrayList<>();
        List<Integer> calls = new ArrayList<>();
        for (int i = 0; i < events.size(); i++) {
            if (!(events.get(i) instanceof Trace.Call call)) {
                continue;
            }
            int current = starts.size() - 1;
            if (current >= 0 && same(call.target(), tour.get(current))) {
                calls.set(current, calls.get(current) + 1);
            } else if (current + 1 < tour.size() && same(call.target(), tour.get(current + 1))) {
                starts.add(i);
                calls.add(1);
            } else {
                throw new IllegalArgumentException("robot " + robot.id() + " called doReachAvoid for " + call.target()
                        + " at " + call.t() + " s, which is not the tour's next point");
            }
        }
        List<Leg> legs = new ArrayList<>();
        for (int leg = 0; leg < tour.size(); leg++) {
            if (leg >= starts.size()) {
                legs.add(new Leg(tour.get(leg), OptionalDouble.empty(), 0, 0));
                continue;
            }
            int from = starts.get(leg);
            int to = leg + 1 < starts.size() ? starts.get(leg + 1) : events.size();
            legs.add(new Leg(tour.get(leg), time(events, from, to), overshoot(robot, tour.get(leg), from, to),
                    calls.get(leg)));
        }
        return legs;
    }

    private static boolean same(ItemPosition a, ItemPosition b) {
        return a.distance(b) <= SAME_POINT_MM;
    }

    /** From the leg's first call to the first {@code done} after its latest call, before the next leg. */
    private static OptionalDouble time(List<Trace.Event> events, int from, int to) {
        int latestCall = from;
        for (int i = from; i < to; i++) {
            Trace.Event event = events.get(i);
            if (event instanceof Trace.Call) {
                latestCall = i;
            } else if (event instanceof Trace.Flags flags && flags.done() && i > latestCall) {
                return OptionalDouble.of(flags.t() - events.get(from).t());
            }
        }
        return OptionalDouble.empty();
    }

    private static double overshoot(Trace.RobotTrace robot, ItemPosition target, int from, int to) {
        List<Trace.Event> events = robot.events();
        boolean planar = robot.dims() == 2;
        int inside = -1;
        for (int i = from; i < to && inside < 0; i++) {
            if (events.get(i) instanceof Trace.Position p && distance(p.position(), target, planar) <= robot.qdMm()) {
                inside = i;
            }
        }
        if (inside < 0) {
            return 0;
        }
        ItemPosition before = positionAtOrBefore(events, events.get(inside).t() - APPROACH_LOOKBACK_S);
        double ux = target.x() - before.x();
        double uy = target.y() - before.y();
        double uz = planar ? 0 : target.z() - before.z();
        double length = Math.sqrt(ux * ux + uy * uy + uz * uz);
        if (length == 0) {
            return 0;
        }
        double past = 0;
        for (int i = inside; i < to; i++) {
            if (events.get(i) instanceof Trace.Position p) {
                ItemPosition q = p.position();
                double along = (q.x() - target.x()) * ux + (q.y() - target.y()) * uy
                        + (planar ? 0 : (q.z() - target.z()) * uz);
                past = Math.max(past, along / length);
            }
        }
        return past;
    }

    /** The latest position at or before {@code tS}; the robot's first one if it has none so early. */
    private static ItemPosition positionAtOrBefore(List<Trace.Event> events, double tS) {
        ItemPosition found = null;
        for (Trace.Event event : events) {
            if (event instanceof Trace.Position p) {
                if (p.t() > tS) {
                    return found != null ? found : p.position();
                }
                found = p.position();
            }
        }
        return found;
    }

    private static double distance(ItemPosition a, ItemPosition b, boolean planar) {
        return planar ? a.planarDistance(b) : a.distance(b);
    }
}
