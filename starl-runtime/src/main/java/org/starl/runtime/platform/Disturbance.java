package org.starl.runtime.platform;

/** The air moving around a robot, mm/s in world axes; what a plant model makes of it is its own affair. */
public record Disturbance(double windXMmPerS, double windYMmPerS, double windZMmPerS) {

    /** Still air. */
    public static final Disturbance NONE = new Disturbance(0, 0, 0);
}
