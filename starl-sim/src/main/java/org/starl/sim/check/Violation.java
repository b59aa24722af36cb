package org.starl.sim.check;

/** One breach of the semantics: which robot, which property, when, and why in words. */
public record Violation(int robot, String property, double t, String why) {

    /** {@code robot 2: D1 at 12.35 s: done was set but ...}. */
    @Override
    public String toString() {
        return "robot " + robot + ": " + property + " at " + t + " s: " + why;
    }
}
