package org.starl.platforms.ardrone2;

import org.starl.platforms.ardrone2.control.FlightState;
import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.Platforms;

/** The platform as the runtime finds it. */
class ArDrone2Test {

    @Test
    void theRuntimeFindsItByName() {
        Platform platform = Platforms.named("ardrone2");
        assertThat(platform).isInstanceOf(ArDrone2.class);
        assertThat(platform.name()).isEqualTo(ArDrone2.NAME);
    }

    @Test
    void itsParametersAreTheDocumentedOnes() {
        PlatformParameters p = new ArDrone2().defaults();
        assertThat(p.qdMm()).isEqualTo(150);
        assertThat(p.dtS()).isEqualTo(1.0);
        assertThat(p.radiusMm()).isEqualTo(340);
        assertThat(p.dims()).isEqualTo(3);
        assertThat(p.programPeriodS()).isEqualTo(0.1);
        assertThat(p.controlPeriodS()).isEqualTo(0.03);
        assertThat(p.sensorPeriodS()).isEqualTo(0.03);
        assertThat(p.maxSpeedMmPerS()).isEqualTo(TrackerGains.DEFAULT.maxSpeedMmPerS());
        assertThat(p.waypointToleranceMm()).isEqualTo(200);
    }

    @Test
    void aDroneStartsLandedOnTheGroundOrHoveringInTheAir() {
        ArDrone2 platform = new ArDrone2();
        DroneModel onGround = (DroneModel) platform.newPlant(platform.defaults(), Pose.of(100, 200, 0, 1));
        assertThat(onGround.flightState()).isEqualTo(FlightState.LANDED);
        assertThat(onGround.pose()).isEqualTo(Pose.of(100, 200, 0, 1));
        DroneModel slightlyBelow = (DroneModel) platform.newPlant(platform.defaults(), Pose.of(100, 200, -4, 1));
        assertThat(slightlyBelow.pose().position().z()).as("a noisy fix below the floor starts on it").isZero();
        DroneModel inTheAir = (DroneModel) platform.newPlant(platform.defaults(), Pose.of(100, 200, 1200, 1));
        assertThat(inTheAir.flightState()).isEqualTo(FlightState.HOVERING);
        assertThat(inTheAir.altitudeMm()).isEqualTo(1200);
    }
}
