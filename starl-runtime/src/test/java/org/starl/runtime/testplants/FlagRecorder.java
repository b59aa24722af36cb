package org.starl.runtime.testplants;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Workspace;
import org.starl.runtime.trace.TraceSink;

/**
 * Records the control variables as a trace does and checks D1, D2, F1, F2 and A1 on the
 * record: currentPos and the flags are piecewise constant between recorded events.
 */
public final class FlagRecorder implements TraceSink {
    /** The state from {@code timeMicros} on, until the next sample. */
    public record Sample(long timeMicros, ItemPosition position, boolean active, boolean done, boolean failed) {
    }

    private final List<Sample> samples = new ArrayList<>();
    private final List<Long> calls = new ArrayList<>();
    private ItemPosition target = ItemPosition.ORIGIN;
    private Obstacles unsafe = Obstacles.NONE;
    private ItemPosition position = ItemPosition.ORIGIN;
    private boolean active;
    private boolean done;
    private boolean failed;
    private final List<String> plans = new ArrayList<>();

    @Override
    public void position(long t, ItemPosition p, double yaw) {
        position = p;
        add(t);
    }

    @Override
    public void reachAvoid(long t, ItemPosition newTarget, Obstacles newUnsafe) {
        target = newTarget;
        unsafe = newUnsafe;
        calls.add(t);
    }

    @Override
    public void flags(long t, boolean a, boolean d, boolean f) {
        active = a;
        done = d;
        failed = f;
        add(t);
    }

    @Override
    public void planFound(long t, List<ItemPosition> waypoints, double lengthMm, int nodes) {
        plans.add("found " + waypoints.size());
    }

    @Override
    public void planGaveUp(long t, String reason, int nodes) {
        plans.add("gave up: " + reason);
    }

    private void add(long t) {
        samples.add(new Sample(t, position, active, done, failed));
    }

    public List<String> plans() {
        return plans;
    }

    public Sample last() {
        return samples.get(samples.size() - 1);
    }

    /**
     * Checks the five properties over the segment from the only call to {@code endMicros}.
     * D2 and F2 are judged only for spells that end {@code slackMicros} before the end, so the
     * controller has had time to react.
     */
    public void assertSemantics(Workspace workspace, double qdMm, long dtMicros, long endMicros, long slackMicros) {
        assertThat(calls).as("one doReachAvoid call").hasSize(1);
        long t0 = calls.get(0);
        List<Sample> segment = samples.stream().filter(s -> s.timeMicros() >= t0).toList();
        boolean reachSeen = reach(stateAt(t0), workspace, qdMm);
        boolean crossedSeen = crossed(stateAt(t0), workspace, qdMm);
        boolean doneSeen = false;
        boolean failedSeen = false;
        for (Sample s : segment) {
            reachSeen |= reach(s, workspace, qdMm);
            crossedSeen |= crossed(s, workspace, qdMm);
            if (s.done()) {
                assertThat(reachSeen).as("D1: done at %d without reach before", s.timeMicros()).isTrue();
            }
            if (s.failed()) {
                assertThat(crossedSeen).as("F1: failed at %d without crossed before", s.timeMicros()).isTrue();
            }
            if (s.active()) {
                assertThat(doneSeen || failedSeen).as("A1: active at %d after done or failed", s.timeMicros()).isFalse();
                assertThat(s.done() || s.failed()).as("A1 at %d", s.timeMicros()).isFalse();
            }
            assertThat(doneSeen && !s.done()).as("done cleared without a new call at %d", s.timeMicros()).isFalse();
            assertThat(failedSeen && !s.failed()).as("failed cleared without a new call").isFalse();
            doneSeen |= s.done();
            failedSeen |= s.failed();
        }
        if (longestSpell(segment, endMicros - slackMicros, s -> reach(s, workspace, qdMm)) >= dtMicros) {
            assertThat(last().done()).as("D2: reach persisted for d_t but done is not set at the end").isTrue();
        }
        if (longestSpell(segment, endMicros - slackMicros, s -> crossed(s, workspace, qdMm)) >= dtMicros) {
            assertThat(last().failed()).as("F2: crossed persisted for d_t but failed is not set at the end").isTrue();
        }
    }

    private Sample stateAt(long t) {
        Sample at = new Sample(t, ItemPosition.ORIGIN, false, false, false);
        for (Sample s : samples) {
            if (s.timeMicros() <= t) {
                at = s;
            }
        }
        return at;
    }

    private static long longestSpell(List<Sample> segment, long until, java.util.function.Predicate<Sample> holds) {
        long best = 0;
        long since = -1;
        for (Sample s : segment) {
            if (s.timeMicros() > until) {
                break;
            }
            if (holds.test(s)) {
                if (since < 0) {
                    since = s.timeMicros();
                }
            } else if (since >= 0) {
                best = Math.max(best, s.timeMicros() - since);
                since = -1;
            }
        }
        if (since >= 0) {
            best = Math.max(best, until - since);
        }
        return best;
    }

    private boolean reach(Sample s, Workspace workspace, double qdMm) {
        return workspace.distance(s.position(), target) <= qdMm;
    }

    private boolean crossed(Sample s, Workspace workspace, double qdMm) {
        return !unsafe.isEmpty() && workspace.distance(s.position(), unsafe) <= qdMm;
    }
}
