package org.starl.sim.engine;

import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.avoid.SensedRobots;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.random.RandomSource;
import org.starl.sim.scenario.Scenario;

/**
 * What each simulated robot senses of the others, for collision avoidance: the world's true
 * positions, with the scenario's position noise added per robot asking, within the sensing
 * range; velocities are estimated from successive positions, as a robot on a motion-capture
 * feed estimates them. A spatial grid answers each query from the robots near it, so a robot
 * pays for its neighbours, not for the whole team. The grid is rebuilt after every physics
 * step ({@link #refresh}), on the run's thread, the only time the world moves: robots running
 * side by side on several threads only read it.
 */
final class SensedNeighbours {
    private final World world;
    private final double[] radiusMm;
    private final double noiseMm;
    private final Double sensingRangeMm;
    private final SpatialGrid grid;
    private final boolean[] present;
    private final double[] x;
    private final double[] y;
    private final double[] z;
    private final double[] vx;
    private final double[] vy;
    private long builtAtMicros = Long.MIN_VALUE;

    /** What the robots sense of each other in {@code world}, as it is now. */
    SensedNeighbours(Scenario scenario, World world) {
        int n = scenario.robots().size();
        this.world = world;
        this.radiusMm = new double[n];
        for (Scenario.RobotSpec robot : scenario.robots()) {
            radiusMm[robot.id()] = robot.parameters().radiusMm();
        }
        this.noiseMm = scenario.environment().positionNoiseMm();
        this.sensingRangeMm = scenario.environment().sensingRangeMm();
        ItemPosition min = scenario.world().min();
        ItemPosition max = scenario.world().max();
        double cellForDensity = Math.sqrt((max.x() - min.x()) * (max.y() - min.y()) / n);
        this.grid = new SpatialGrid(min.x(), min.y(), max.x(), max.y(), Math.max(1000, cellForDensity), n);
        this.present = new boolean[n];
        java.util.Arrays.fill(present, true);
        this.x = new double[n];
        this.y = new double[n];
        this.z = new double[n];
        this.vx = new double[n];
        this.vy = new double[n];
        refresh(0);
    }

    /** What robot {@code id} senses, with its own noise drawn from {@code noise}. */
    NeighbourSource forRobot(int id, RandomSource noise) {
        // A walk of its own: the robot senses on its own thread.
        SpatialGrid.Walk walk = grid.walk();
        return (atX, atY, rangeMm, into) -> sense(id, noise, walk, atX, atY, rangeMm, into);
    }

    private void sense(int self, RandomSource noise, SpatialGrid.Walk walk, double atX, double atY, double rangeMm,
                       SensedRobots into) {
        double range = sensingRangeMm == null ? rangeMm : Math.min(rangeMm, sensingRangeMm);
        for (int other = walk.from(atX, atY, range); other >= 0; other = walk.next()) {
            if (other == self) {
                continue;
            }
            double dx = x[other] - atX;
            double dy = y[other] - atY;
            if (dx * dx + dy * dy > range * range) {
                continue;
            }
            double sensedX = x[other];
            double sensedY = y[other];
            if (noiseMm > 0) {
                sensedX += noiseMm * noise.nextGaussian();
                sensedY += noiseMm * noise.nextGaussian();
            }
            into.add(other, sensedX, sensedY, z[other], vx[other], vy[other], radiusMm[other]);
        }
    }

    /** Takes the world's positions at {@code nowMicros}, and velocities since the last refresh. */
    void refresh(long now) {
        if (now == builtAtMicros) {
            return;
        }
        double sinceS = builtAtMicros == Long.MIN_VALUE ? 0 : (now - builtAtMicros) / 1e6;
        // The world's own position arrays, not its poses: refreshed after every step, this must not build n poses.
        for (int i = 0; i < x.length; i++) {
            double nowX = world.xMm(i);
            double nowY = world.yMm(i);
            if (sinceS > 0) {
                vx[i] = (nowX - x[i]) / sinceS;
                vy[i] = (nowY - y[i]) / sinceS;
            }
            x[i] = nowX;
            y[i] = nowY;
            z[i] = world.zMm(i);
        }
        grid.rebuild(x, y, present, x.length);
        builtAtMicros = now;
    }
}
