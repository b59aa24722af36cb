package org.starl.platforms.irobotcreate;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.Path;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import org.starl.platforms.irobotcreate.driver.CreateDriver;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.RobotLink;

/**
 * An iRobot Create on a serial line: a pair of streams to its Open Interface, whether a
 * serial device opened as a file ({@code starl run}) or a phone's Bluetooth SPP socket. It
 * reads the Create's sensors, puts it in safe mode, and holds its wheels
 * ({@link HeldCreate}) until {@link #release()}; {@link #park()} stops it and leaves it
 * passive.
 */
public final class CreateLink implements RobotLink {
    private final CreateDriver driver;
    private final HeldCreate wheels;
    private final String line;

    private CreateLink(InputStream fromCreate, OutputStream toCreate, double axleMm, String line) {
        this.line = line;
        driver = new CreateDriver(fromCreate, toCreate, new CreateKinematics(axleMm));
        driver.sensors().startReader("starl-create-reader");
        driver.motion().startSafe();
        wheels = new HeldCreate(driver.motion());
    }

    /**
     * The Create on the serial {@code device}, set up with stty first if {@code baud} is given.
     *
     * @param axleMm the Create's axle length, mm ({@link CreateModel.Settings#axleMm()})
     */
    static CreateLink onDevice(Path device, Integer baud, double axleMm) throws IOException {
        if (baud != null) {
            SerialLine.configure(device, baud);
        }
        return new CreateLink(new FileInputStream(device.toFile()), new FileOutputStream(device.toFile()), axleMm,
                "the serial link");
    }

    /**
     * The Create at the other end of {@code fromCreate} and {@code toCreate}, a Create of
     * {@code platform}'s model; {@code line} names the link in a failure ("the Bluetooth link").
     */
    public static CreateLink onStreams(InputStream fromCreate, OutputStream toCreate, IRobotCreate platform,
                                       String line) {
        return new CreateLink(fromCreate, toCreate, platform.modelSettings().axleMm(), line);
    }

    @Override
    public Actuators actuators() {
        return wheels;
    }

    @Override
    public void release() {
        wheels.release();
    }

    @Override
    public String failure() {
        IOException error = driver.sensors().readError();
        return error == null ? null : line + " to the Create failed: " + error.getMessage();
    }

    @Override
    public void park() {
        wheels.hold();
        driver.motion().start();
    }

    @Override
    public boolean parked() {
        return true;
    }

    /** Closes the driver and its streams. */
    @Override
    public void close() {
        driver.close();
    }
}
