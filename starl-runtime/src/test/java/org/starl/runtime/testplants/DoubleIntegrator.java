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

/**
 * An aerial test platform: a point mass in 3D with bounded acceleration (a double
 * integrator), pushed by wind, and a velocity-command tracker that can overshoot.
 */
public final class DoubleIntegrator implements Platform {
    static final double MAX_SPEED_MM_PER_S = 600;
    static final double MAX_ACCEL_MM_PER_S2 = 800;
    /** Wind drag: acceleration per unit of wind speed relative to the robot, 1/s. */
    static final double DRAG_PER_S = 0.5;

    public static final PlatformParameters PARAMETERS = new PlatformParameters(
            80, 0.5, 200, 3, 0.1, 0.05, 0.05, MAX_SPEED_MM_PER_S, 100);

    /** The point mass's one command: a desired velocity. */
    public interface Velocity extends Actuators {
        void command(double vx, double vy, double vz);
    }

    @Override
    public String name() {
        return "test-double-integrator";
    }

    @Override
    public PlatformParameters defaults() {
        return PARAMETERS;
    }

    @Override
    public PlantModel newPlant(PlatformParameters parameters, Pose start) {
        ItemPosition p = start.position();
        return new Model(p.x(), p.y(), p.z());
    }

    @Override
    public WaypointTracker newTracker(PlatformParameters parameters, Actuators actuators) {
        Velocity velocity = (Velocity) actuators;
        return new WaypointTracker() {
            @Override
            public void step(Pose current, ItemPosition waypoint, double dtS) {
                double gain = 1.2;
                double vx = gain * (waypoint.x() - current.position().x());
                double vy = gain * (waypoint.y() - current.position().y());
                double vz = gain * (waypoint.z() - current.position().z());
                double speed = Math.sqrt(vx * vx + vy * vy + vz * vz);
                double scale = speed > MAX_SPEED_MM_PER_S ? MAX_SPEED_MM_PER_S / speed : 1;
                velocity.command(vx * scale, vy * scale, vz * scale);
            }

            @Override
            public void hold() {
                velocity.command(0, 0, 0);
            }
        };
    }

    static final class Model implements PlantModel, Velocity {
        final double[] p = new double[3];
        final double[] v = new double[3];
        final double[] wanted = new double[3];

        Model(double x, double y, double z) {
            p[0] = x;
            p[1] = y;
            p[2] = z;
        }

        @Override
        public void command(double vx, double vy, double vz) {
            wanted[0] = vx;
            wanted[1] = vy;
            wanted[2] = vz;
        }

        @Override
        public void stop() {
            command(0, 0, 0);
        }

        @Override
        public Pose pose() {
            return Pose.of(p[0], p[1], p[2], 0);
        }

        @Override
        public double speedMmPerS() {
            return Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        }

        @Override
        public Actuators actuators() {
            return this;
        }

        @Override
        public void step(double dtS, Disturbance disturbance, RandomSource noise) {
            double[] wind = {disturbance.windXMmPerS(), disturbance.windYMmPerS(), disturbance.windZMmPerS()};
            for (int axis = 0; axis < 3; axis++) {
                double accel = Math.max(-MAX_ACCEL_MM_PER_S2, Math.min(MAX_ACCEL_MM_PER_S2, 3.0 * (wanted[axis] - v[axis])));
                accel += DRAG_PER_S * (wind[axis] - v[axis]) * (wind[axis] != 0 ? 1 : 0);
                v[axis] += accel * dtS;
                p[axis] += v[axis] * dtS;
            }
        }

        @Override
        public void haltAt(Pose pose) {
            p[0] = pose.position().x();
            p[1] = pose.position().y();
            p[2] = pose.position().z();
            java.util.Arrays.fill(v, 0);
        }

        @Override
        public PlantModel copy() {
            Model copy = new Model(p[0], p[1], p[2]);
            System.arraycopy(v, 0, copy.v, 0, 3);
            System.arraycopy(wanted, 0, copy.wanted, 0, 3);
            return copy;
        }
    }
}
