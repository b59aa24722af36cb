package org.starl.runtime.platform;

import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;

/**
 * A platform's dynamics: its state, its inputs (set through {@link #actuators()}) and a step
 * function. Deterministic given the inputs, the disturbance and the random source.
 * Mutable, for the hot loops of simulation and planning; {@link #copy()} gives an
 * independent model in the same state.
 */
public interface PlantModel {

    /** The true pose now. */
    Pose pose();

    /**
     * The true position's x now, mm: that of {@link #pose()}, read without building a pose. The
     * simulator reads every robot's position after every physics step, and building a pose for
     * that was, at 10,000 robots, a sixteenth of a patrol's samples; the three below read the
     * rest of the pose in place likewise. A model whose state holds them overrides all four.
     */
    default double xMm() {
        return pose().position().x();
    }

    /** The true position's y now, mm: that of {@link #pose()}. */
    default double yMm() {
        return pose().position().y();
    }

    /** The true position's z now, mm: that of {@link #pose()}. */
    default double zMm() {
        return pose().position().z();
    }

    /** The true heading now, rad: that of {@link #pose()}. */
    default double yawRad() {
        return pose().yawRad();
    }

    /** Speed over ground (or through the air), mm/s: how the simulator tells a robot at rest. */
    double speedMmPerS();

    /** The inputs of this model, as the platform's commands. */
    Actuators actuators();

    /**
     * Advances the state by {@code dtS} seconds under the current inputs.
     *
     * @param disturbance wind acting on the robot ({@link Disturbance#NONE} in the planner)
     * @param noise       the source of any process noise; a model without noise ignores it
     */
    void step(double dtS, Disturbance disturbance, RandomSource noise);

    /** Stops the robot where it is, as contact with an obstacle or another robot would. */
    void haltAt(Pose pose);

    /** An independent model in the same state with the same inputs. */
    PlantModel copy();
}
