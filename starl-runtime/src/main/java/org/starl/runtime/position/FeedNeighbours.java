package org.starl.runtime.position;

import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Map;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.avoid.SensedRobots;
import org.starl.runtime.avoid.VelocityEstimate;
import org.starl.runtime.time.Clock;

/**
 * The other bodies of the position feed, as a real robot's {@link NeighbourSource}: a
 * localisation server sends every body's fix to every robot, and this keeps the latest fix of
 * each body that is not this robot, with a velocity estimated from successive fixes. A body
 * named in the team takes that robot's id (so two robots break a tie by id, as in the
 * simulator); any other tracked body (a person, a box on a trolley) has id -1, which makes a
 * robot leave all the avoiding to itself. A body whose last fix is older than the staleness
 * timeout is forgotten.
 *
 * <p>Every body's fixes pass a {@link PlausibleTrack}: a team robot's by the team's
 * {@link FixPlausibility}, any other body's by the (usually faster) one for other bodies, so a
 * spoofed or garbled fix cannot make a neighbour jump; dropped fixes are counted. At most
 * {@link #MAX_BODIES} bodies besides the team are kept: a new name beyond them takes the place
 * of the body heard from least recently if that one is stale, and is otherwise counted and
 * ignored, so a hostile feed can neither fill the robot's memory nor crowd out the bodies
 * that are really there for longer than the staleness timeout. Runs on the robot's clock.
 */
public final class FeedNeighbours implements NeighbourSource {
    /** The most bodies kept besides the team's robots. */
    public static final int MAX_BODIES = 1024;
    /** Time constant of the velocity estimate, s. */
    static final double VELOCITY_FILTER_S = 0.1;

    private final Map<String, Integer> teamIds;
    private final double radiusMm;
    private final long staleMicros;
    private final Clock clock;
    private final FixPlausibility teamPlausibility;
    private final FixPlausibility otherPlausibility;
    /** In access order: the first is the body heard from least recently. */
    private final Map<String, Body> bodies = new LinkedHashMap<>(16, 0.75f, true);
    private int otherBodies;
    private long ignoredBodies;
    private long implausibleOfForgotten;

    /**
     * @param teamIds           the feed name of each robot of the team, with its id
     * @param radiusMm          the radius assumed for every other body, mm
     * @param staleMicros       how old a fix may be before its body is forgotten
     * @param teamPlausibility  how fast a robot of the team can move
     * @param otherPlausibility how fast any other body can move
     */
    public FeedNeighbours(Map<String, Integer> teamIds, double radiusMm, long staleMicros, Clock clock,
                          FixPlausibility teamPlausibility, FixPlausibility otherPlausibility) {
        this.teamIds = new LinkedHashMap<>(teamIds);
        this.radiusMm = radiusMm;
        this.staleMicros = staleMicros;
        this.clock = clock;
        this.teamPlausibility = teamPlausibility;
        this.otherPlausibility = otherPlausibility;
    }

    /** A fix of another body arrived (on the robot's clock). */
    public void fixed(PositionFix fix) {
        long now = clock.nowMicros();
        Body body = bodies.get(fix.name());
        if (body == null) {
            Integer id = teamIds.get(fix.name());
            if (id == null && otherBodies >= MAX_BODIES && !forgetLeastRecentIfStale(now)) {
                ignoredBodies++;
                return;
            }
            body = id == null ? new Body(-1, otherPlausibility) : new Body(id, teamPlausibility);
            otherBodies += id == null ? 1 : 0;
            bodies.put(fix.name(), body);
        }
        body.update(fix, now);
    }

    /** Fixes of new bodies beyond {@link #MAX_BODIES} that were ignored. */
    public long ignoredBodies() {
        return ignoredBodies;
    }

    /** Fixes of other bodies dropped as implausible. */
    public long implausible() {
        long total = implausibleOfForgotten;
        for (Body body : bodies.values()) {
            total += body.track.implausible();
        }
        return total;
    }

    @Override
    public void senseNear(double xMm, double yMm, double rangeMm, SensedRobots into) {
        long now = clock.nowMicros();
        for (Body body : bodies.values()) {
            if (now - body.atMicros > staleMicros) {
                continue;
            }
            double dx = body.x - xMm;
            double dy = body.y - yMm;
            if (dx * dx + dy * dy <= rangeMm * rangeMm) {
                into.add(body.id, body.x, body.y, body.z, body.velocity.xMmPerS(), body.velocity.yMmPerS(), radiusMm);
            }
        }
    }

    /** Forgets the body heard from least recently, if it is not a team robot and its fix is stale. */
    private boolean forgetLeastRecentIfStale(long nowMicros) {
        Iterator<Body> eldest = bodies.values().iterator();
        while (eldest.hasNext()) {
            Body body = eldest.next();
            if (nowMicros - body.atMicros <= staleMicros) {
                return false;
            }
            if (body.id < 0) {
                implausibleOfForgotten += body.track.implausible();
                eldest.remove();
                otherBodies--;
                return true;
            }
        }
        return false;
    }

    /** One tracked body: its last accepted fix and velocity. */
    private static final class Body {
        final int id;
        final VelocityEstimate velocity = new VelocityEstimate(VELOCITY_FILTER_S);
        final PlausibleTrack track;
        double x;
        double y;
        double z;
        long atMicros = Long.MIN_VALUE;

        Body(int id, FixPlausibility plausibility) {
            this.id = id;
            this.track = new PlausibleTrack(plausibility);
        }

        void update(PositionFix fix, long nowMicros) {
            PlausibleTrack.Verdict verdict = track.offer(fix.position(), nowMicros);
            if (!verdict.accepted()) {
                return;
            }
            if (verdict == PlausibleTrack.Verdict.FRESH) {
                // After a gap the old fix says nothing about the speed.
                velocity.reset();
            }
            x = fix.position().x();
            y = fix.position().y();
            z = fix.position().z();
            velocity.update(x, y, nowMicros);
            atMicros = nowMicros;
        }
    }
}
