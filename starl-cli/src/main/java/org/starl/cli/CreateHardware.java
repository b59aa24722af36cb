package org.starl.cli;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import org.starl.platforms.irobotcreate.CreateDriver;
import org.starl.platforms.irobotcreate.CreateKinematics;
import org.starl.platforms.irobotcreate.HeldCreate;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.platform.Actuators;

/** An iRobot Create on a serial device, opened as a file (set up with stty if a baud rate is given). */
final class CreateHardware implements Hardware {
    private final CreateDriver driver;
    private final HeldCreate wheels;

    CreateHardware(RobotConfig config) throws IOException {
        if (config.baud() != null) {
            SerialLine.configure(config.device(), config.baud());
        }
        driver = new CreateDriver(new FileInputStream(config.device().toFile()),
                new FileOutputStream(config.device().toFile()),
                new CreateKinematics(((IRobotCreate) config.platform()).modelSettings().axleMm()));
        driver.startReader("starl-create-reader");
        driver.startSafe();
        wheels = new HeldCreate(driver);
    }

    @Override
    public Actuators actuators() {
        return wheels;
    }

    @Override
    public void hold() {
        wheels.hold();
    }

    @Override
    public void release() {
        wheels.release();
    }

    @Override
    public String failure() {
        IOException error = driver.readError();
        return error == null ? null : "the serial link to the Create failed: " + error.getMessage();
    }

    @Override
    public void park() {
        wheels.hold();
        driver.stop();
        driver.start();
    }

    @Override
    public boolean parked() {
        return true;
    }

    @Override
    public void close() {
        driver.close();
    }
}
