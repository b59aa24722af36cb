package org.starl.runtime.testplants;

import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.WaypointTracker;
import org.starl.runtime.random.RandomSource;

/** A ground test platform: a unicycle with speed and turn-rate limits, and a turn-then-drive tracker. */
public final class Unicycle implements Platform {
    static final double MAX_SPEED_MM_PER_S = 400;
    static final double MAX_TURN_RAD_PER_S = 2.0;

    public static final PlatformParameters PARAMETERS = new PlatformParameters(
            50, 0.5, 150, 2, 0.1, 0.05, 0.05, MAX_SPEED_MM_PER_S, 60);

    /** The unicycle's one command. */
    public interface Drive extends Actuators {
        void drive(double speedMmPerS, double turnRadPerS);
    }

    @Override
    public String name() {
        return "test-unicycle";
    }

    @Override
    public PlatformParameters defaults() {
        return PARAMETERS;
    }

    @Override
    public PlantModel newPlant(PlatformParameters parameters, Pose start) {
        return new Model(start.position().x(), start.position().y(), start.yawRad());
    }

    @Override
    public WaypointTracker newTracker(PlatformParameters parameters, Actuators actuators) {
        Drive drive = (Drive) actuators;
        return new WaypointTracker() {
            @Override
            public void step(Pose current, ItemPosition waypoint, double dtS) {
                double dx = waypoint.x() - current.position().x();
                double dy = waypoint.y() - current.position().y();
                double distance = Math.hypot(dx, dy);
                double error = wrap(Math.atan2(dy, dx) - current.yawRad());
                double turn = clamp(3.0 * error, MAX_TURN_RAD_PER_S);
                double speed = Math.abs(error) > 0.6 ? 0 : Math.min(MAX_SPEED_MM_PER_S, 2.0 * distance) * Math.cos(error);
                drive.drive(speed, distance < 5 ? 0 : turn);
            }

            @Override
            public void hold() {
                drive.drive(0, 0);
            }
        };
    }

    // Always through atan2, unlike Angles.wrapRad, which keeps an angle already in range to the bit:
    // this plant's runs (and the traces the tests compare) were made this way.
    static double wrap(double angle) {
        return Math.atan2(Math.sin(angle), Math.cos(angle));
    }

    static double clamp(double value, double limit) {
        return Math.max(-limit, Math.min(limit, value));
    }

    static final class Model implements PlantModel, Drive {
        double x;
        double y;
        double theta;
        double speed;
        double turn;

        Model(double x, double y, double theta) {
            this.x = x;
            this.y = y;
            this.theta = theta;
        }

        @Override
        public void drive(double speedMmPerS, double turnRadPerS) {
            speed = clamp(speedMmPerS, MAX_SPEED_MM_PER_S);
            turn = clamp(turnRadPerS, MAX_TURN_RAD_PER_S);
        }

        @Override
        public void stop() {
            drive(0, 0);
        }

        @Override
        public Pose pose() {
            return Pose.of(x, y, 0, theta);
        }

        @Override
        public double speedMmPerS() {
            return Math.abs(speed);
        }

        @Override
        public Actuators actuators() {
            return this;
        }

        @Override
        public void step(double dtS, Disturbance disturbance, RandomSource noise) {
            x += speed * Math.cos(theta) * dtS;
            y += speed * Math.sin(theta) * dtS;
            theta = wrap(theta + turn * dtS);
        }

        @Override
        public void haltAt(Pose pose) {
            x = pose.position().x();
            y = pose.position().y();
            speed = 0;
            turn = 0;
        }

        @Override
        public PlantModel copy() {
            Model copy = new Model(x, y, theta);
            copy.speed = speed;
            copy.turn = turn;
            return copy;
        }
    }
}
