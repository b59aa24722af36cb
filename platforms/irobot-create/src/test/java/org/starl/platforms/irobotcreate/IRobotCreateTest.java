package org.starl.platforms.irobotcreate;

import org.starl.platforms.irobotcreate.control.CreateActuators;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Actuators;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.platform.Platforms;

/** The platform as the runtime finds and uses it. */
class IRobotCreateTest {

    @Test
    void theServiceLoaderFindsTheCreateByName() {
        Platform platform = Platforms.named("irobot-create");
        assertThat(platform).isInstanceOf(IRobotCreate.class);
        assertThat(Platforms.all()).extracting(Platform::name).contains("irobot-create");
    }

    @Test
    void theParametersAreTheDocumentedOnes() {
        PlatformParameters p = new IRobotCreate().defaults();
        assertThat(p.qdMm()).isEqualTo(50);
        assertThat(p.dtS()).isEqualTo(1.0);
        assertThat(p.radiusMm()).isEqualTo(165);
        assertThat(p.dims()).isEqualTo(2);
        assertThat(p.programPeriodS()).isEqualTo(0.1);
        assertThat(p.controlPeriodS()).isEqualTo(0.05);
        assertThat(p.sensorPeriodS()).isEqualTo(0.05);
        assertThat(p.maxSpeedMmPerS()).isEqualTo(500);
        assertThat(p.waypointToleranceMm()).isEqualTo(100);
        // The planner's goal tolerance, min(waypoint tolerance, q_d / 2), is wider than where the tracker parks.
        assertThat(Math.min(p.waypointToleranceMm(), p.qdMm() / 2)).isGreaterThan(CreateTracker.Gains.DEFAULT.arrivedWithinMm());
    }

    @Test
    void plantsAreNoiseFreeCreateModelsAtTheStart() {
        IRobotCreate platform = new IRobotCreate(CreateModel.Settings.CREATE_2.withNoise(0.2), CreateTracker.Gains.DEFAULT);
        CreateModel plant = (CreateModel) platform.newPlant(platform.defaults(), Pose.of(10, 20, 0, 1));
        assertThat(plant.settings().wheelSpeedNoise()).as("the planner simulates these").isZero();
        assertThat(plant.settings().axleMm()).isEqualTo(235);
        assertThat(plant.pose()).isEqualTo(Pose.of(10, 20, 0, 1));
        assertThat(plant.speedMmPerS()).isZero();
    }

    @Test
    void theTrackerDrivesOnlyCreateActuators() {
        IRobotCreate platform = new IRobotCreate();
        Actuators foreign = () -> { };
        assertThatThrownBy(() -> platform.newTracker(platform.defaults(), foreign))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("CreateActuators");
        assertThat(platform.newTracker(platform.defaults(),
                platform.newPlant(platform.defaults(), Pose.of(0, 0, 0, 0)).actuators())).isInstanceOf(CreateTracker.class);
    }
}
