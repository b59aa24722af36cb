package org.starl.runtime.position;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Consumer;
import org.starl.runtime.avoid.Neighbour;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.avoid.VelocityEstimate;
import org.starl.runtime.time.Clock;

/**
 * The other bodies of the position feed, as a real robot's {@link NeighbourSource}: a
 * localisation server sends every body's fix to every robot, and this keeps the latest fix of
 * each body that is not this robot, with a velocity estimated from successive fixes. A body
 * named in the team takes that robot's id (so two robots break a tie by id, as in the
 * simulator); any other tracked body (a person, a box on a trolley) has id -1, which makes a
 * robot leave all the avoiding to itself. A body whose last fix is older than the staleness
 * timeout is forgotten. At most {@link #MAX_BODIES} bodies are kept: a feed naming more is
 * counted and the extra names ignored, so a hostile feed cannot fill the robot's memory.
 * Runs on the robot's clock.
 */
public final class FeedNeighbours implements NeighbourSource {
    /** The most bodies kept. */
    public static final int MAX_BODIES = 1024;
    /** Time constant of the velocity estimate, s. */
    static final double VELOCITY_FILTER_S = 0.1;

    private final Map<String, Integer> teamIds;
    private final double radiusMm;
    private final long staleMicros;
    private final Clock clock;
    private final Map<String, Body> bodies = new LinkedHashMap<>();
    private long ignoredBodies;

    /**
     * @param teamIds     the feed name of each robot of the team, with its id
     * @param radiusMm    the radius assumed for every other body, mm
     * @param staleMicros how old a fix may be before its body is forgotten
     */
    public FeedNeighbours(Map<String, Integer> teamIds, double radiusMm, long staleMicros, Clock clock) {
        this.teamIds = new LinkedHashMap<>(teamIds);
        this.radiusMm = radiusMm;
        this.staleMicros = staleMicros;
        this.clock = clock;
    }

    /** A fix of another body arrived (on the robot's clock). */
    public void fixed(PositionFix fix) {
        long now = clock.nowMicros();
        Body body = bodies.get(fix.name());
        if (body == null) {
            if (bodies.size() >= MAX_BODIES) {
                ignoredBodies++;
                return;
            }
            Integer id = teamIds.get(fix.name());
            body = new Body(id == null ? -1 : id);
            bodies.put(fix.name(), body);
        }
        body.update(fix, now);
    }

    /** Fixes of bodies beyond {@link #MAX_BODIES} that were ignored. */
    public long ignoredBodies() {
        return ignoredBodies;
    }

    @Override
    public void forEachNear(double xMm, double yMm, double rangeMm, Consumer<Neighbour> visitor) {
        long now = clock.nowMicros();
        for (Body body : bodies.values()) {
            if (now - body.atMicros > staleMicros) {
                continue;
            }
            double dx = body.x - xMm;
            double dy = body.y - yMm;
            if (dx * dx + dy * dy <= rangeMm * rangeMm) {
                visitor.accept(new Neighbour(body.id, body.x, body.y, body.z, body.velocity.xMmPerS(),
                        body.velocity.yMmPerS(), radiusMm));
            }
        }
    }

    /** One tracked body: its last fix and velocity. */
    private static final class Body {
        final int id;
        final VelocityEstimate velocity = new VelocityEstimate(VELOCITY_FILTER_S);
        double x;
        double y;
        double z;
        long atMicros = Long.MIN_VALUE;

        Body(int id) {
            this.id = id;
        }

        void update(PositionFix fix, long nowMicros) {
            x = fix.position().x();
            y = fix.position().y();
            z = fix.position().z();
            velocity.update(x, y, nowMicros);
            atMicros = nowMicros;
        }
    }
}
