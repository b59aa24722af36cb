package org.starl.runtime.platform;

import org.starl.runtime.geom.Pose;

/**
 * A kind of robot: what a platform module implements, and the only thing the runtime and
 * the simulator know of it. Platforms are found with {@link java.util.ServiceLoader} (see
 * {@link Platforms}); no code outside a platform's module names one.
 *
 * <p>A platform bundles its parameters ({@code q_d}, {@code d_t}, radius, periods, limits),
 * a plant model of its dynamics (the simulator's physics, and what the planner simulates to
 * check a path), and its way-point tracker, which drives either a plant model or the real
 * robot's driver through the same {@link Actuators}.
 */
public interface Platform {

    /** The path margin of a platform that does not choose its own, mm. */
    double DEFAULT_PATH_MARGIN_MM = 40;

    /** The name scenarios and robot configs use, e.g. {@code irobot-create}. */
    String name();

    /** The platform's parameters as chosen and documented by its module. */
    PlatformParameters defaults();

    /** A model of one robot of this platform at rest at {@code start} (on the ground, for aircraft). */
    PlantModel newPlant(PlatformParameters parameters, Pose start);

    /**
     * A way-point tracker that commands {@code actuators}: a plant model's or a real robot's.
     *
     * @throws IllegalArgumentException if {@code actuators} are not this platform's
     */
    WaypointTracker newTracker(PlatformParameters parameters, Actuators actuators);

    /**
     * How far beyond its radius the planner keeps this robot from obstacles and from the
     * world's sides, mm: at least how far its tracker strays from a planned path in the
     * conditions the platform is designed for (wind, for an aircraft).
     */
    default double pathMarginMm() {
        return DEFAULT_PATH_MARGIN_MM;
    }

    /**
     * How {@code starl run} reaches a real robot of this platform, checked from the platform's
     * section of a robot config (docs/deployment.md).
     *
     * @throws LinkSettingsException naming the key that is wrong, missing or not this platform's
     */
    default RobotLink.Opener link(LinkSettings settings) {
        throw settings.invalid("name", "starl run has no driver for " + name() + " robots");
    }
}
