package org.starl.platforms.fakes.create;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.function.Supplier;
import org.starl.platforms.irobotcreate.CreateTracker;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.platforms.irobotcreate.driver.CreateDriver;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.PlatformParameters;

/**
 * Drives a square through a {@link CreateDriver} with the platform's own tracker, closing
 * the loop over the driver's odometry: the way a phone would drive a Create without an
 * external position feed. Call {@link #tick()} every control period; {@link #finished}
 * counts down once the robot has parked at the last corner. At each corner it notes the
 * odometry and the true pose (from the fake Create) to compare.
 */
final class SquareDrive {
    /** What the driver reckoned and where the robot really was, when a corner was passed. */
    record Corner(ItemPosition corner, Pose odometry, Pose truth) {
    }

    final CountDownLatch finished = new CountDownLatch(1);
    final List<Corner> corners = new ArrayList<>();
    private final CreateDriver driver;
    private final CreateTracker tracker;
    private final Supplier<Pose> truth;
    private final PlatformParameters parameters;
    private final List<ItemPosition> waypoints;
    private int next;
    private boolean done;

    /** A square of {@code sideMm} to the left of the robot, starting at the origin facing +x. */
    SquareDrive(CreateDriver driver, Supplier<Pose> truth, double sideMm) {
        this.driver = driver;
        this.truth = truth;
        this.parameters = IRobotCreate.PARAMETERS;
        this.tracker = new CreateTracker(CreateTracker.Gains.DEFAULT, driver.motion().kinematics(), driver.motion(), IRobotCreate.AVOIDANCE.referenceAheadMm());
        this.waypoints = new ArrayList<>();
        waypoints.add(ItemPosition.of(sideMm, 0));
        waypoints.add(ItemPosition.of(sideMm, sideMm));
        waypoints.add(ItemPosition.of(0, sideMm));
        waypoints.add(ItemPosition.of(0, 0));
    }

    /** One control step. */
    void tick() {
        if (done) {
            return;
        }
        Pose pose = driver.sensors().odometry();
        ItemPosition target = waypoints.get(next);
        double distance = pose.position().planarDistance(target);
        boolean last = next == waypoints.size() - 1;
        if (!last && distance <= parameters.waypointToleranceMm()) {
            corners.add(new Corner(target, pose, truth.get()));
            next++;
            target = waypoints.get(next);
        } else if (last && distance <= CreateTracker.Gains.DEFAULT.arrivedWithinMm()) {
            tracker.step(pose, target, parameters.controlPeriodS());
            corners.add(new Corner(target, pose, truth.get()));
            done = true;
            finished.countDown();
            return;
        }
        tracker.step(pose, target, parameters.controlPeriodS());
    }

    /** True once parked at the last corner. */
    boolean done() {
        return done;
    }
}
