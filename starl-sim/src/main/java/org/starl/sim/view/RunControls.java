package org.starl.sim.view;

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

    /** True for a live run, whose robots' radios can be switched off. */
    boolean radioControl();

    void toggleRadio(int robot);

    /** True for a replay, which has a time slider. */
    boolean seekable();

    double endS();

    void seek(double tS);

    /** The window was closed. */
    void closed();
}
