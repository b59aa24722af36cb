package org.starl.platforms.ardrone2;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import org.starl.platforms.ardrone2.control.DroneControl;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.driver.ArDroneDriver;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.AvoidanceParameters;
import org.starl.runtime.platform.LinkSettings;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.platform.WaypointTracker;
import org.starl.runtime.time.Clock;

/**
 * The Parrot AR.Drone 2.0 with its indoor hull: {@link DroneModel} for the physics,
 * {@link DroneTracker} for way-points, and the AT-command / navdata driver in
 * {@code org.starl.platforms.ardrone2.driver} for the real drone. The parameters were chosen
 * from what model and tracker achieve in the wind this platform is designed for
 * ({@link #DESIGN_WIND_MEAN_MM_PER_S} mean plus gusts of {@link #DESIGN_GUST_SIGMA_MM_PER_S});
 * docs/platforms.md gives the measurements.
 */
public final class ArDrone2 implements Platform {
    /** The name scenarios use. */
    public static final String NAME = "ardrone2";
    /** Mean wind the parameters were chosen for, mm/s. */
    public static final double DESIGN_WIND_MEAN_MM_PER_S = 1000;
    /** Standard deviation of the gusts the parameters were chosen for, mm/s (time constant 2 s). */
    public static final double DESIGN_GUST_SIGMA_MM_PER_S = 500;

    /**
     * How a drone avoids other robots: a 1.2 s horizon (longer ones make a crowd of drones
     * timid: swaps took 1.3 times as long with 2.5 s), 900 mm/s while it avoids, steering its centre (a quadrotor moves in any direction), 150 mm
     * kept beyond the bodies (it tilts to change its velocity, so it lags what avoidance asks),
     * and a call given up as blocked after 8 s without progress.
     */
    public static final AvoidanceParameters AVOIDANCE = new AvoidanceParameters(1.2, 900, 0, 150, 8.0);

    /** q_d, d_t, radius, dims, program, control and sensor periods, top speed, way-point tolerance, avoidance. */
    public static final PlatformParameters PARAMETERS = new PlatformParameters(
            150, 1.0, 340, 3, 0.1, 0.03, 0.03, TrackerGains.DEFAULT.maxSpeedMmPerS(), 200, AVOIDANCE);

    @Override
    public String name() {
        return NAME;
    }

    /** How far a leg may stray from its straight line in the design wind, mm (docs/platforms.md: at most 201 mm). */
    public static final double PATH_MARGIN_MM = 100;

    @Override
    public PlatformParameters defaults() {
        return PARAMETERS;
    }

    /** The planner keeps a drone this far beyond its radius from walls: gusts push it off its path. */
    @Override
    public double pathMarginMm() {
        return PATH_MARGIN_MM;
    }

    /**
     * A drone at rest at {@code start}: landed if the start is at most
     * {@link DroneModel#AIRBORNE_ABOVE_MM} above z = 0, hovering there otherwise (the planner
     * models a flying robot from its pose alone).
     */
    @Override
    public PlantModel newPlant(PlatformParameters parameters, Pose start) {
        return new DroneModel(Airframe.AR_DRONE_2_INDOOR_HULL, DroneLimits.INDOOR, start);
    }

    @Override
    public WaypointTracker newTracker(PlatformParameters parameters, Actuators actuators) {
        if (!(actuators instanceof DroneControl)) {
            throw new IllegalArgumentException("the ardrone2 tracker drives DroneControl actuators, not "
                    + (actuators == null ? "null" : actuators.getClass().getName()));
        }
        return new DroneTracker(TrackerGains.DEFAULT, (DroneControl) actuators);
    }

    /**
     * A drone on Wi-Fi: {@code address} (required, its host; the drone's access point is
     * 192.168.1.1), {@code atPort} and {@code navdataPort} (optional, 5556 and 5554).
     */
    @Override
    public RobotLink.Opener link(LinkSettings settings) {
        settings.allowOnly(NAME, "address", "atPort", "navdataPort");
        String host = settings.requiredText("address");
        InetAddress address;
        try {
            address = InetAddress.getByName(host);
        } catch (UnknownHostException e) {
            throw settings.invalid("address", "unknown host " + host);
        }
        InetSocketAddress at = new InetSocketAddress(address, settings.port("atPort", ArDroneDriver.AT_PORT));
        InetSocketAddress navdata = new InetSocketAddress(address,
                settings.port("navdataPort", ArDroneDriver.NAVDATA_PORT));
        return new RobotLink.Opener() {
            @Override
            public String where() {
                return host + ":" + at.getPort();
            }

            @Override
            public RobotLink open(Clock clock) throws IOException {
                return new DroneLink(at, navdata, clock);
            }
        };
    }
}
