package org.starl.sim.scenario;

import java.nio.file.Path;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;

/**
 * A scenario ready to run: every default applied, every robot placed, every name resolved.
 * Units: millimetres, seconds, radians. {@code robotContact} false lets robots pass through
 * each other (for studying coordination apart from collisions);
 * {@code robotAvoidance} false turns off the controllers' collision avoidance between robots.
 * {@code record} names the program variables whose changes the trace records (empty: none).
 */
public record Scenario(String name, Path file, long seed, double untilS, Bounds world, Obstacles obstacles,
                       boolean robotContact, boolean robotAvoidance, List<ItemPosition> waypoints, List<RobotSpec> robots, NetworkSpec network,
                       EnvironmentSpec environment, List<FaultSpec> faults, StopWhen stopWhen, List<String> record) {

    /** The world's bounds. */
    public record Bounds(ItemPosition min, ItemPosition max) {
    }

    /** One robot: its id (file order from 0), platform and parameters, start pose and the app it runs. */
    public record RobotSpec(int id, Platform platform, PlatformParameters parameters, Pose start, Path app) {
    }

    /** The radio: per-message delay ± jitter (uniform), loss and duplication probabilities, optional range. */
    public record NetworkSpec(double delayMs, double jitterMs, double loss, double duplicate, Double rangeMm) {
    }

    /**
     * Wind (mean speed, gust strength, direction the wind blows towards), position noise, and
     * how far a robot senses other robots ({@code sensingRangeMm}, null for no limit).
     */
    public record EnvironmentSpec(double windMps, double gustMps, double windDirectionRad, double positionNoiseMm,
                                  Double sensingRangeMm) {
    }

    /** A scripted fault. */
    public sealed interface FaultSpec {
        /** When it happens, seconds. */
        double atS();
    }

    /** Robot {@code robot} stops for good at {@code atS}: program, controller, radio. */
    public record Crash(double atS, int robot) implements FaultSpec {
    }

    /** From {@code atS} to {@code untilS} no message passes between robots of different groups. */
    public record Partition(double atS, double untilS, List<List<Integer>> groups) implements FaultSpec {
    }

    /** When a run ends before {@code until}. */
    public enum StopWhen {
        /** Only at {@code until}. */
        TIME,
        /** Once every live program is idle, nothing moves, no message is in flight and all replicas agree. */
        ALL_DONE
    }
}
