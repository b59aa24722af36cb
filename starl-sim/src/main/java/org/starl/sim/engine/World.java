package org.starl.sim.engine;

import java.util.function.IntConsumer;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.platform.PlantModel;
import org.starl.runtime.random.RandomSource;
import org.starl.sim.scenario.Scenario;

/**
 * The physical world of a simulation: every robot's plant model stepped together every
 * {@link #STEP_MICROS}, wind on aerial robots, and contact. A robot that would touch an
 * obstacle or the world's boundary stops where it was, against it, as a real Create's bumper
 * stops it; nothing passes through walls. Contact between robots is resolved over every
 * touching pair by a {@link ContactSolver}: robots that bump keep only the part of their step
 * along each other's surface, or stay where they were, so that no two bodies overlap at the
 * end of a step. Crashed robots stay where they are, as obstacles. The run's closest approach
 * of two robots is kept ({@link ClosestApproach}).
 */
final class World {
    /** The physics step: 10 ms. */
    static final long STEP_MICROS = 10_000;
    private static final double STEP_S = STEP_MICROS / 1e6;
    /** Gusts: a first-order Gauss–Markov process per axis with this time constant. */
    static final double GUST_TIME_CONSTANT_S = 2.0;
    private static final double MOVING_MM_PER_S = 1.0;
    /**
     * Plant steps are shared out among the threads from this many robots on: a step of a few
     * hundred plants takes less time than waking the other threads.
     */
    private static final int PLANTS_WORTH_SHARING = 512;
    /**
     * Cells of the contact grid per robot, were the robots spread evenly. Robots that crowd
     * (a race's way-point, a jam) fill cells unevenly: with one cell a robot, 256 racing Creates
     * put dozens in the cells at the way-point for contact to look at; with four, contact looks
     * at 3.6 robots per robot and step in that race.
     */
    private static final double CONTACT_CELLS_PER_ROBOT = 4;

    /** Told when a robot comes into contact. */
    interface ContactListener {
        void contact(int robot, String with);
    }

    private final Scenario.Bounds bounds;
    private final Obstacles obstacles;
    private final boolean hasObstacles;
    private final PlantModel[] plants;
    private final double[] radiusMm;
    private final int[] dims;
    private final RandomSource[] noise;
    private final RandomSource[] gusts;
    private final boolean[] alive;
    private final boolean[] touching;
    private final double[] travelledMm;
    private final double[] gustX;
    private final double[] gustY;
    private final double meanWindX;
    private final double meanWindY;
    private final double gustMmPerS;
    private final ContactListener contacts;
    private final boolean robotContact;

    private final double[] x;
    private final double[] y;
    private final double[] z;
    /** Every robot's heading where {@code x}, {@code y} and {@code z} put it. */
    private final double[] yawRad;
    private final boolean[] present;
    private final SpatialGrid contactGrid;
    private final SpatialGrid radioGrid;
    /** The radio grid's walk, or null with it: asked on one thread (below). */
    private final SpatialGrid.Walk radioWalk;
    /**
     * True once robots moved or crashed since the radio grid was built: it is rebuilt when next
     * asked, not after every step, since in most steps no one broadcasts (at 10,000 robots its
     * rebuild after every step was 2 % of a patrol's time). Asked only as held sends are
     * released, between windows, so on one thread.
     */
    private boolean radioGridStale;
    /**
     * Every robot's position before the step, as the contact solver reads them, and its heading:
     * the pose a robot stopped by a wall goes back to. Copied from the position arrays, which
     * hold the plant's pose between steps: a pose built at each step's start, and kept, was one
     * object per robot and step that escaped (at 10,000 robots a tenth of the profile's samples).
     */
    private final double[] beforeX;
    private final double[] beforeY;
    private final double[] beforeZ;
    private final double[] beforeYawRad;
    private final boolean[] stopped;
    /**
     * By robot: what its plant's step ran into ("wall" or "obstacle"), or null. Found in the
     * plant's own step, so on the step's threads; acted on after, in robot-id order, as every
     * contact is.
     */
    private final String[] ranInto;
    private final ContactSolver contactSolver;
    private final ClosestApproach closest;

    World(Scenario scenario, PlantModel[] plants, RandomSource[] noise, RandomSource[] gusts, ContactListener contacts) {
        int n = plants.length;
        this.bounds = scenario.world();
        this.obstacles = scenario.obstacles();
        this.hasObstacles = !obstacles.isEmpty();
        this.plants = plants;
        this.noise = noise;
        this.gusts = gusts;
        this.contacts = contacts;
        this.robotContact = scenario.robotContact();
        this.radiusMm = new double[n];
        this.dims = new int[n];
        double largestRadius = 1;
        for (Scenario.RobotSpec robot : scenario.robots()) {
            radiusMm[robot.id()] = robot.parameters().radiusMm();
            dims[robot.id()] = robot.parameters().dims();
            largestRadius = Math.max(largestRadius, robot.parameters().radiusMm());
        }
        this.alive = new boolean[n];
        java.util.Arrays.fill(alive, true);
        this.touching = new boolean[n];
        this.travelledMm = new double[n];
        this.gustX = new double[n];
        this.gustY = new double[n];
        Scenario.EnvironmentSpec environment = scenario.environment();
        this.meanWindX = environment.windMps() * 1000 * Math.cos(environment.windDirectionRad());
        this.meanWindY = environment.windMps() * 1000 * Math.sin(environment.windDirectionRad());
        this.gustMmPerS = environment.gustMps() * 1000;
        this.x = new double[n];
        this.y = new double[n];
        this.z = new double[n];
        this.yawRad = new double[n];
        this.present = new boolean[n];
        java.util.Arrays.fill(present, true);
        this.beforeX = new double[n];
        this.beforeY = new double[n];
        this.beforeZ = new double[n];
        this.beforeYawRad = new double[n];
        this.ranInto = new String[n];
        this.stopped = new boolean[n];
        ItemPosition min = bounds.min();
        ItemPosition max = bounds.max();
        // Contact cells are never smaller than a robot, and come CONTACT_CELLS_PER_ROBOT to a robot over the
        // floor, so that a crowd fills no cell with dozens of robots for every query to look at.
        double cellForDensity = Math.sqrt((max.x() - min.x()) * (max.y() - min.y()) / n);
        this.contactGrid = new SpatialGrid(min.x(), min.y(), max.x(), max.y(),
                Math.max(2 * largestRadius, cellForDensity / Math.sqrt(CONTACT_CELLS_PER_ROBOT)), n);
        Double range = scenario.network().rangeMm();
        this.radioGrid = range == null ? null
                : new SpatialGrid(min.x(), min.y(), max.x(), max.y(), Math.max(range, cellForDensity), n);
        this.radioWalk = radioGrid == null ? null : radioGrid.walk();
        this.contactSolver = new ContactSolver(radiusMm, dims, largestRadius, contactGrid,
                (robot, px, py, pz) -> boundaryContact(robot, px, py, pz) != null,
                this::touchedRobot, beforeX, beforeY, beforeZ, x, y, z, alive);
        this.closest = new ClosestApproach(radiusMm, dims, largestRadius, contactGrid);
        for (int i = 0; i < n; i++) {
            keep(i);
        }
        if (radioGrid != null) {
            radioGrid.rebuild(x, y, alive, n);
        }
        // The run's closest approach starts with the robots where they are placed.
        contactGrid.rebuild(x, y, present, n);
        for (int i = 0; i < n; i++) {
            closest.moved(i, 0, 0, 0);
        }
        closest.update(x, y, z, 0, 0);
    }

    /**
     * One physics step of every robot, then contact; {@code nowMicros} is the time the step ends.
     * Each plant steps on its own (its own noise and gusts), so {@code workers} step them side by
     * side; contact, which pairs robots, is resolved after, in robot-id order.
     */
    void step(long nowMicros, RobotWorkers workers) {
        if (plants.length >= PLANTS_WORTH_SHARING) {
            workers.forEachRobot(plants.length, this::stepPlant);
        } else {
            for (int i = 0; i < plants.length; i++) {
                stepPlant(i);
            }
        }
        java.util.Arrays.fill(stopped, false);
        for (int i = 0; i < plants.length; i++) {
            if (ranInto[i] != null) {
                stop(i, ranInto[i]);
                ranInto[i] = null;
                keep(i);
            }
        }
        contactGrid.rebuild(x, y, present, plants.length);
        // The contact grid holds where the plants put the robots; contact may move some of them from there.
        double offGridMm = robotContact ? resolveRobotContact() : 0;
        for (int i = 0; i < plants.length; i++) {
            // Only a robot contact moved is elsewhere than the arrays say: its plant has the last word.
            if (robotContact && contactSolver.adjusted(i)) {
                keep(i);
            }
            double dx = x[i] - beforeX[i];
            double dy = y[i] - beforeY[i];
            double planarMm = Math.sqrt(dx * dx + dy * dy);
            // A robot pushing against something stays in contact until it gets away from it.
            if (!stopped[i] && planarMm > 0) {
                touching[i] = false;
            }
            travelledMm[i] += planarMm;
            closest.moved(i, dx, dy, z[i] - beforeZ[i]);
        }
        radioGridStale = true;
        closest.update(x, y, z, offGridMm, nowMicros);
    }

    /**
     * Robot {@code i}'s plant steps, and where it put the robot goes into the position arrays,
     * with what it ran into, if anything. Touches robot {@code i}'s entries alone: the plants
     * step side by side.
     */
    private void stepPlant(int i) {
        beforeX[i] = x[i];
        beforeY[i] = y[i];
        beforeZ[i] = z[i];
        beforeYawRad[i] = yawRad[i];
        if (alive[i]) {
            plants[i].step(STEP_S, wind(i), noise[i]);
            keep(i);
            ranInto[i] = boundaryContact(i, x[i], y[i], z[i]);
        }
    }

    /**
     * Every robot's step, cut back where it would overlap another robot more than before (see
     * {@link ContactSolver}); returns the farthest contact moved a robot in the plane.
     */
    private double resolveRobotContact() {
        contactSolver.solve();
        for (int k = 0; k < contactSolver.adjustedCount(); k++) {
            int i = contactSolver.adjustedRobot(k);
            // Turning on the spot is kept, even for a robot held where it was: a round body's heading touches nothing.
            plants[i].haltAt(Pose.of(x[i], y[i], z[i], yawRad[i]));
        }
        return contactSolver.largestAdjustmentMm();
    }

    /** Contact cut back robot {@code i}'s step, or bumped it, against robot {@code other}. */
    private void touchedRobot(int i, int other) {
        if (!alive[i]) {
            return;
        }
        stopped[i] = true;
        if (!touching[i]) {
            touching[i] = true;
            contacts.contact(i, "robot " + other);
        }
    }

    private Disturbance wind(int i) {
        if (dims[i] != 3) {
            return Disturbance.NONE;
        }
        if (gustMmPerS > 0) {
            double decay = STEP_S / GUST_TIME_CONSTANT_S;
            double kick = gustMmPerS * Math.sqrt(2 * decay);
            gustX[i] += -gustX[i] * decay + kick * gusts[i].nextGaussian();
            gustY[i] += -gustY[i] * decay + kick * gusts[i].nextGaussian();
        }
        return new Disturbance(meanWindX + gustX[i], meanWindY + gustY[i], 0);
    }

    /** "wall" or "obstacle" if robot {@code i} at (px, py, pz) would touch one, else null. */
    private String boundaryContact(int i, double px, double py, double pz) {
        double r = radiusMm[i];
        if (px < bounds.min().x() + r || px > bounds.max().x() - r
                || py < bounds.min().y() + r || py > bounds.max().y() - r
                || (dims[i] == 3 && pz > bounds.max().z() - r)) {
            return "wall";
        }
        if (hasObstacles && obstacles.distanceMm(new ItemPosition(px, py, pz), dims[i]) < r) {
            return "obstacle";
        }
        return null;
    }

    private void stop(int i, String with) {
        if (stopped[i]) {
            return;
        }
        stopped[i] = true;
        plants[i].haltAt(new Pose(new ItemPosition(beforeX[i], beforeY[i], beforeZ[i]), beforeYawRad[i]));
        if (!touching[i]) {
            touching[i] = true;
            contacts.contact(i, with);
        }
    }

    /** The robot has crashed: it stops where it is and moves no more. */
    void freeze(int i) {
        alive[i] = false;
        plants[i].actuators().stop();
        plants[i].haltAt(plants[i].pose());
        keep(i);
        radioGridStale = true;
    }

    /** True if robots a and b are within {@code rangeMm} of each other in the plane. */
    boolean withinRange(int a, int b, double rangeMm) {
        double dx = x[a] - x[b];
        double dy = y[a] - y[b];
        return dx * dx + dy * dy <= rangeMm * rangeMm;
    }

    /** Every live robot other than {@code a} within {@code rangeMm} of it. */
    void forEachInRange(int a, double rangeMm, IntConsumer visitor) {
        if (radioGridStale) {
            radioGrid.rebuild(x, y, alive, plants.length);
            radioGridStale = false;
        }
        for (int b = radioWalk.from(x[a], y[a], rangeMm); b >= 0; b = radioWalk.next()) {
            if (b != a && withinRange(a, b, rangeMm)) {
                visitor.accept(b);
            }
        }
    }

    /**
     * Robot {@code i}'s plant's pose, read in place, into the position arrays the grids, contact
     * and the senses read, and the heading. Between steps a plant changes only where this is
     * called after.
     */
    private void keep(int i) {
        PlantModel plant = plants[i];
        x[i] = plant.xMm();
        y[i] = plant.yMm();
        z[i] = plant.zMm();
        yawRad[i] = plant.yawRad();
    }

    /**
     * Where robot {@code i} was at the end of the last step (or as placed, before the first):
     * between steps, where it is. Read in place, without building its pose.
     */
    double xMm(int i) {
        return x[i];
    }

    double yMm(int i) {
        return y[i];
    }

    double zMm(int i) {
        return z[i];
    }

    /** The true pose of robot {@code i}. */
    Pose pose(int i) {
        return plants[i].pose();
    }

    /** The closest two robots came so far (at the end of a step, after contact), or null if there are fewer than two. */
    ClosestRobots closestRobots() {
        return closest.closest();
    }

    /** How far robot {@code i} has moved in the plane. */
    double travelledMm(int i) {
        return travelledMm[i];
    }

    /** True if robot {@code i} is alive and moves faster than 1 mm/s. */
    boolean moving(int i) {
        return alive[i] && plants[i].speedMmPerS() > MOVING_MM_PER_S;
    }
}
