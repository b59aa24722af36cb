package org.starl.runtime.control;

/** What owns a robot's control flags and drives its tracker: started once, halted for good. */
public interface Controller {

    /** Starts watching the control variables and stepping the tracker. */
    void start();

    /** Brings the robot to a safe stop for good and clears {@code active}. */
    void halt();

    /** Position fixes stopped coming: hold the robot and clear {@code active} until they return. */
    void positionLost();

    /** Position fixes are back: carry on with the current call, if any. */
    void positionRegained();
}
