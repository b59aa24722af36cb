package org.starl.runtime.platform;

/**
 * A platform's motion commands. Each platform extends this with its own (a ground robot's
 * {@code straight}, {@code turn}, {@code curve}; a quadrotor's {@code takeOff}, {@code setPitch}, ...);
 * both its plant model and its hardware driver implement them, so that its tracker drives
 * either unchanged.
 */
public interface Actuators {

    /** Stops all motion as the platform safely can: a ground robot halts, an aircraft hovers. */
    void stop();
}
