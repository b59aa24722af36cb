package org.starl.sim.view;

import java.util.Optional;

/**
 * What the window's controls act on: a live run or a replay. Called on the Swing thread;
 * a live run hands the requests over to the run's thread.
 */
interface RunControls {
    /** Seconds of virtual time one press of Step advances. */
    double STEP_S = 0.1;

    /** The picture to draw now. */
    Snapshot latest();

    /** Called at each repaint of the window (a replay advances its clock here). */
    void tick();

    boolean paused();

    void setPaused(boolean paused);

    /** Advances {@link #STEP_S} and pauses. */
    void step();

    /** Times real time; infinity for as fast as it goes. */
    void setSpeed(double speed);

    double speed();

    /** The robots' radios, which a live run can switch off and on; empty for a replay. */
    Optional<RadioSwitch> radios();

    /** The time line a replay can be moved along; empty for a live run. */
    Optional<Timeline> timeline();

    /** The window was closed. */
    void closed();

    /** Switches a robot's radio off, or back on. */
    interface RadioSwitch {
        void toggle(int robot);
    }

    /** A recorded run's time line, for the slider. */
    interface Timeline {
        /** The run's last time, seconds. */
        double endS();

        /** Shows the run at {@code tS} (clamped to the run). */
        void seek(double tS);
    }
}
