package org.starl.sim.check;

import org.starl.runtime.control.Controller;
import org.starl.runtime.control.ControllerFactory;
import org.starl.runtime.vars.ControlFlags;
import org.starl.runtime.vars.VariableHolder;

/**
 * A controller that cheats, for tests that show the checker (and the robustness values) catch
 * it on a real robot stack: one control period after each call it sets {@code flags}, wherever
 * the robot is, and it never moves the robot.
 */
final class FlagsAfterEachCall implements Controller, VariableHolder.Listener {
    private final ControllerFactory.Parts parts;
    private final VariableHolder.ControllerPort port;
    private final ControlFlags flags;

    private FlagsAfterEachCall(ControllerFactory.Parts parts, ControlFlags flags) {
        this.parts = parts;
        this.flags = flags;
        this.port = parts.holder().claimControllerPort();
    }

    /** Controllers that set {@code flags} after each call. */
    static ControllerFactory setting(ControlFlags flags) {
        return parts -> new FlagsAfterEachCall(parts, flags);
    }

    @Override
    public void start() {
        parts.holder().addListener(this);
    }

    @Override
    public void halt() {
        parts.tracker().hold();
    }

    @Override
    public void positionLost() {
        parts.tracker().hold();
    }

    @Override
    public void positionRegained() {
    }

    @Override
    public void reachAvoidCalled() {
        parts.clock().schedule(parts.parameters().controlPeriodMicros(), () -> port.setFlags(flags));
    }
}
