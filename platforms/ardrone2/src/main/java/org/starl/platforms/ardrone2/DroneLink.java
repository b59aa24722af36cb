package org.starl.platforms.ardrone2;

import java.io.IOException;
import java.net.InetSocketAddress;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.platforms.ardrone2.driver.ArDroneDriver;
import org.starl.platforms.ardrone2.driver.UdpDatagramPort;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.time.Clock;

/** A Parrot AR.Drone 2.0 over Wi-Fi: AT commands and navdata over UDP, on the robot's clock. */
final class DroneLink implements RobotLink {
    private final ArDroneDriver driver;
    private final HeldDrone drone;

    DroneLink(InetSocketAddress atAddress, InetSocketAddress navdataAddress, Clock clock) throws IOException {
        UdpDatagramPort at = UdpDatagramPort.to(new InetSocketAddress(0), atAddress);
        UdpDatagramPort navdata;
        try {
            navdata = UdpDatagramPort.to(new InetSocketAddress(0), navdataAddress);
        } catch (IOException | RuntimeException e) {
            at.close();
            throw e;
        }
        driver = new ArDroneDriver(clock, at, navdata, DroneLimits.INDOOR);
        drone = new HeldDrone(driver);
        clock.execute(driver::start);
    }

    @Override
    public Actuators actuators() {
        return drone;
    }

    @Override
    public void release() {
        drone.release();
    }

    @Override
    public String failure() {
        return null;
    }

    @Override
    public void park() {
        drone.hold();
        drone.land();
    }

    @Override
    public boolean parked() {
        return driver.flightState() == FlightState.LANDED;
    }

    @Override
    public void close() {
        driver.close();
    }
}
