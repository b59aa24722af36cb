package org.starl.platforms.irobotcreate;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import org.starl.platforms.irobotcreate.driver.CreateDriver;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.RobotLink;

/** An iRobot Create on a serial device, opened as a file (set up with stty if a baud rate is given). */
final class CreateLink implements RobotLink {
    private final CreateDriver driver;
    private final HeldCreate wheels;

    CreateLink(Path device, Integer baud, double axleMm) throws IOException {
        if (baud != null) {
            SerialLine.configure(device, baud);
        }
        driver = new CreateDriver(new FileInputStream(device.toFile()), new FileOutputStream(device.toFile()),
                new CreateKinematics(axleMm));
        driver.sensors().startReader("starl-create-reader");
        driver.motion().startSafe();
        wheels = new HeldCreate(driver.motion());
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
        IOException error = driver.sensors().readError();
        return error == null ? null : "the serial link to the Create failed: " + error.getMessage();
    }

    @Override
    public void park() {
        wheels.hold();
        driver.motion().stop();
        driver.motion().start();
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
