package org.starl.runtime.vars;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.time.Clock;
import org.starl.runtime.trace.TraceSink;

/**
 * The control API variables of one robot (SEMANTICS §2) with their single-writer rule
 * enforced: each writer claims its port once, and only a port can write.
 *
 * <table>
 *   <caption>Writers</caption>
 *   <tr><th>variable</th><th>writer</th><th>port</th></tr>
 *   <tr><td>targetPos, unsafePos</td><td>the program</td><td>{@link ProgramPort}</td></tr>
 *   <tr><td>currentPos</td><td>the position sensor</td><td>{@link PositionPort}</td></tr>
 *   <tr><td>active, done, failed</td><td>the controller</td><td>{@link ControllerPort}</td></tr>
 *   <tr><td>blocked</td><td>the controller</td><td>{@link ControllerPort}</td></tr>
 * </table>
 *
 * <p>A {@code doReachAvoid} call is the one write by the program that touches the flags:
 * as the call completes it sets {@code active} and clears {@code done} and {@code failed},
 * and the holder itself clears {@code blocked}.
 * Every change is reported to the {@link Listener}s and, but for {@code blocked} (which the
 * trace has no event for), to the {@link TraceSink}.
 * Used on the robot's clock only.
 */
public final class VariableHolder {
    private final Clock clock;
    private final TraceSink trace;
    private final List<Listener> listeners = new ArrayList<>();

    private ItemPosition targetPos = ItemPosition.ORIGIN;
    private Obstacles unsafePos = Obstacles.NONE;
    private long reachAvoidCalls;
    private ItemPosition currentPos = ItemPosition.ORIGIN;
    private double currentYawRad;
    private boolean hasPosition;
    private ControlFlags flags = ControlFlags.IDLE;
    private boolean blocked;

    private boolean programPortClaimed;
    private boolean positionPortClaimed;
    private boolean controllerPortClaimed;

    /** A holder whose changes are stamped with {@code clock} and reported to {@code trace}. */
    public VariableHolder(Clock clock, TraceSink trace) {
        this.clock = clock;
        this.trace = trace;
    }

    /** Target of the last {@code doReachAvoid}; the origin before any call. */
    public ItemPosition targetPos() {
        return targetPos;
    }

    /** Unsafe set of the last {@code doReachAvoid}; empty before any call. */
    public Obstacles unsafePos() {
        return unsafePos;
    }

    /** How many {@code doReachAvoid} calls have completed; a controller compares it to notice a new one. */
    public long reachAvoidCalls() {
        return reachAvoidCalls;
    }

    /** The last recorded position; the origin until the first fix. */
    public ItemPosition currentPos() {
        return currentPos;
    }

    /** Heading of the last recorded position, radians counter-clockwise from +x. */
    public double currentYawRad() {
        return currentYawRad;
    }

    /** True once the position sensor has recorded a position. */
    public boolean hasPosition() {
        return hasPosition;
    }

    /** The three control flags. */
    public ControlFlags flags() {
        return flags;
    }

    /**
     * True from the moment the controller gave the last {@code doReachAvoid} call up because the
     * robot made no progress, until the next call completes; false before any call. StarL's
     * {@code blocked}.
     */
    public boolean blocked() {
        return blocked;
    }

    /** Registers a listener of changes; listeners are called in the order they were added. */
    public void addListener(Listener listener) {
        listeners.add(listener);
    }

    /** Told of each change of the control variables, right after it happened. */
    public interface Listener {
        /** {@code currentPos} was recorded (it may hold the same value as before). */
        default void positionRecorded() { }

        /** A {@code doReachAvoid} call completed. */
        default void reachAvoidCalled() { }

        /** A flag changed. */
        default void flagsChanged() { }

        /** {@code blocked} changed. */
        default void blockedChanged() { }
    }

    /** Claims the program's port. Throws if it was claimed before. */
    public ProgramPort claimProgramPort() {
        programPortClaimed = claim(programPortClaimed, "program");
        return new ProgramPort();
    }

    /** Claims the position sensor's port. Throws if it was claimed before. */
    public PositionPort claimPositionPort() {
        positionPortClaimed = claim(positionPortClaimed, "position");
        return new PositionPort();
    }

    /** Claims the controller's port. Throws if it was claimed before. */
    public ControllerPort claimControllerPort() {
        controllerPortClaimed = claim(controllerPortClaimed, "controller");
        return new ControllerPort();
    }

    private static boolean claim(boolean claimed, String port) {
        if (claimed) {
            throw new IllegalStateException("the " + port + " port of this variable holder is already claimed: "
                    + "each control variable has exactly one writer");
        }
        return true;
    }

    private void setFlags(ControlFlags next) {
        if (!next.equals(flags)) {
            flags = next;
            trace.flags(clock.nowMicros(), next.active(), next.done(), next.failed());
            for (Listener listener : listeners) {
                listener.flagsChanged();
            }
        }
    }

    private void setBlocked(boolean next) {
        if (next != blocked) {
            blocked = next;
            for (Listener listener : listeners) {
                listener.blockedChanged();
            }
        }
    }

    /** The program's writes: {@code targetPos} and {@code unsafePos}, through {@code doReachAvoid}. */
    public final class ProgramPort {
        private ProgramPort() {
        }

        /**
         * {@code targetPos := target, unsafePos := unsafe, active := true, done := false,
         * failed := false}, and {@code blocked := false}: a new call has not been given up.
         */
        public void doReachAvoid(ItemPosition target, Obstacles unsafe) {
            targetPos = target;
            unsafePos = unsafe;
            reachAvoidCalls++;
            trace.reachAvoid(clock.nowMicros(), target, unsafe);
            setBlocked(false);
            setFlags(ControlFlags.STARTED);
            for (Listener listener : listeners) {
                listener.reachAvoidCalled();
            }
        }
    }

    /** The position sensor's write: {@code currentPos}. */
    public final class PositionPort {
        private PositionPort() {
        }

        /** Records a position fix. */
        public void record(ItemPosition position, double yawRad) {
            currentPos = position;
            currentYawRad = yawRad;
            hasPosition = true;
            trace.position(clock.nowMicros(), position, yawRad);
            for (Listener listener : listeners) {
                listener.positionRecorded();
            }
        }
    }

    /** The controller's writes: the flags and {@code blocked}. */
    public final class ControllerPort {
        private ControllerPort() {
        }

        /** Sets the three flags; {@code active} may not be true together with {@code done} or {@code failed}. */
        public void setFlags(ControlFlags next) {
            if (next.active() && (next.done() || next.failed())) {
                throw new IllegalArgumentException("active cannot hold together with done or failed (A1): " + next);
            }
            VariableHolder.this.setFlags(next);
        }

        /**
         * Sets {@code blocked}: true when the controller gives the current call up because the
         * robot made no progress (it clears {@code active} as it does). It stays set until the
         * program's next {@code doReachAvoid} call completes, which clears it; the controller
         * need not clear it itself.
         */
        public void setBlocked(boolean value) {
            VariableHolder.this.setBlocked(value);
        }
    }
}
