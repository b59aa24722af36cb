package org.starl.platforms.irobotcreate;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.starl.platforms.irobotcreate.control.CreateActuators;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.AvoidanceParameters;
import org.starl.runtime.platform.LinkSettings;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.platform.WaypointTracker;
import org.starl.runtime.time.Clock;

/**
 * The iRobot Create as a StarL platform, {@code irobot-create}: its parameters, its plant
 * model, its way-point tracker, and the serial link {@code starl run} drives it over. The parameters and how they were chosen are in
 * {@code docs/platforms.md}.
 */
public final class IRobotCreate implements Platform {
    /** The name scenarios and robot configs use. */
    public static final String NAME = "irobot-create";

    /**
     * How a Create avoids other robots: a 2 s horizon at the tracker's 400 mm/s cruise, steering
     * the point 50 mm ahead of its axle (a unicycle cannot move sideways; that point can), 10 mm
     * kept beyond the bodies (its wheels follow a velocity within one control period), and a
     * call given up as blocked after 8 s without progress.
     */
    public static final AvoidanceParameters AVOIDANCE = new AvoidanceParameters(
            2.0, CreateTracker.Gains.DEFAULT.cruiseSpeedMmPerS(), 50, 10, 8.0);

    /**
     * q_d 50 mm, d_t 1 s, radius 165 mm, 2D, program period 0.1 s, control period 0.05 s,
     * position fixes every 0.05 s, top speed 500 mm/s, way-points passed within 100 mm.
     */
    public static final PlatformParameters PARAMETERS = new PlatformParameters(
            50, 1.0, 165, 2, 0.1, 0.05, 0.05, CreateKinematics.MAX_WHEEL_SPEED_MM_PER_S, 100, AVOIDANCE);

    private final CreateModel.Settings modelSettings;
    private final CreateTracker.Gains gains;

    /** A Create 1 with the documented tracker gains (what {@link java.util.ServiceLoader} makes). */
    public IRobotCreate() {
        this(CreateModel.Settings.CREATE_1, CreateTracker.Gains.DEFAULT);
    }

    /**
     * A Create with other model settings or gains. The plant models it makes never have
     * noise, whatever {@code modelSettings} say: the planner simulates them.
     */
    public IRobotCreate(CreateModel.Settings modelSettings, CreateTracker.Gains gains) {
        this.modelSettings = modelSettings.withNoise(0);
        this.gains = gains;
    }

    @Override
    public String name() {
        return NAME;
    }

    @Override
    public PlatformParameters defaults() {
        return PARAMETERS;
    }

    /** The model settings of the plants this platform makes. */
    public CreateModel.Settings modelSettings() {
        return modelSettings;
    }

    /** The tracker gains of the trackers this platform makes. */
    public CreateTracker.Gains gains() {
        return gains;
    }

    @Override
    public PlantModel newPlant(PlatformParameters parameters, Pose start) {
        return new CreateModel(modelSettings, start);
    }

    @Override
    public WaypointTracker newTracker(PlatformParameters parameters, Actuators actuators) {
        if (!(actuators instanceof CreateActuators)) {
            throw new IllegalArgumentException("the irobot-create tracker drives CreateActuators, not "
                    + (actuators == null ? "null" : actuators.getClass().getName()));
        }
        return new CreateTracker(gains, new CreateKinematics(modelSettings.axleMm()), (CreateActuators) actuators,
                parameters.avoidance().referenceAheadMm());
    }

    /**
     * A Create on a serial device: {@code device} (required, a path relative to the config;
     * it must exist and be readable and writable) and {@code baud} (optional: set with stty).
     */
    @Override
    public RobotLink.Opener link(LinkSettings settings) {
        settings.allowOnly(NAME, "device", "baud");
        Path device = settings.requiredPath("device");
        if (!Files.exists(device)) {
            throw settings.invalid("device", "no such device " + device);
        }
        if (!Files.isReadable(device) || !Files.isWritable(device)) {
            throw settings.invalid("device", "cannot open " + device + " for reading and writing (permissions?)");
        }
        Integer baud = settings.integer("baud");
        if (baud != null && baud <= 0) {
            throw settings.invalid("baud", "must be positive, was " + baud);
        }
        double axleMm = modelSettings.axleMm();
        return new RobotLink.Opener() {
            @Override
            public String where() {
                return device.toString();
            }

            @Override
            public RobotLink open(Clock clock) throws IOException {
                return CreateLink.onDevice(device, baud, axleMm);
            }
        };
    }
}
