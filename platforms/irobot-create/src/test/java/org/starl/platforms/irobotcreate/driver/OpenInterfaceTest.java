package org.starl.platforms.irobotcreate.driver;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.starl.platforms.irobotcreate.control.CreateKinematics;
import org.starl.runtime.util.Lists;

/** Byte-exact encodings against the Open Interface's documented examples, and the driver's mapping of the tracker's commands. */
class OpenInterfaceTest {

    private static int[] unsigned(byte[] bytes) {
        int[] out = new int[bytes.length];
        for (int i = 0; i < bytes.length; i++) {
            out[i] = bytes[i] & 0xff;
        }
        return out;
    }

    @Test
    void modeCommandsAreSingleOpcodes() {
        assertThat(unsigned(OpenInterface.start())).containsExactly(128);
        assertThat(unsigned(OpenInterface.safe())).containsExactly(131);
        assertThat(unsigned(OpenInterface.full())).containsExactly(132);
        assertThat(unsigned(OpenInterface.reset())).containsExactly(7);
        assertThat(unsigned(OpenInterface.stop())).containsExactly(173);
    }

    @Test
    void minus200AtRadius500IsTheSpecsWorkedExample() {
        assertThat(unsigned(OpenInterface.drive(-200, 500))).containsExactly(137, 255, 56, 1, 244);
    }

    @Test
    void straightUsesTheSpecialRadius0x8000() {
        assertThat(unsigned(OpenInterface.driveStraight(300))).containsExactly(137, 1, 44, 128, 0);
        assertThat(unsigned(OpenInterface.driveStraight(-300))).containsExactly(137, 254, 212, 128, 0);
        assertThat(unsigned(OpenInterface.drive(300, OpenInterface.RADIUS_STRAIGHT_ALT))).containsExactly(137, 1, 44, 127, 255);
        assertThat(unsigned(OpenInterface.drive(300, -32768))).containsExactly(137, 1, 44, 128, 0);
    }

    @Test
    void turnsInPlaceBothWays() {
        assertThat(unsigned(OpenInterface.driveTurnInPlace(200, true))).containsExactly(137, 0, 200, 0, 1);
        assertThat(unsigned(OpenInterface.driveTurnInPlace(200, false))).containsExactly(137, 0, 200, 255, 255);
    }

    @Test
    void velocitiesAndRadiiAreClampedToTheLimits() {
        assertThat(unsigned(OpenInterface.driveStraight(900))).containsExactly(137, 1, 244, 128, 0);
        assertThat(unsigned(OpenInterface.driveStraight(-900))).containsExactly(137, 254, 12, 128, 0);
        assertThat(unsigned(OpenInterface.drive(100, 5000))).containsExactly(137, 0, 100, 7, 208);
        assertThat(unsigned(OpenInterface.drive(100, -5000))).containsExactly(137, 0, 100, 248, 48);
        assertThat(unsigned(OpenInterface.driveTurnInPlace(900, true))).containsExactly(137, 1, 244, 0, 1);
        assertThat(unsigned(OpenInterface.driveDirect(900, -900))).containsExactly(145, 1, 244, 254, 12);
    }

    @Test
    void driveDirectSendsRightThenLeft() {
        assertThat(unsigned(OpenInterface.driveDirect(-200, 300))).containsExactly(145, 255, 56, 1, 44);
    }

    @Test
    void sensorCommandsListPacketIds() {
        assertThat(unsigned(OpenInterface.sensors(SensorPacket.VOLTAGE))).containsExactly(142, 22);
        assertThat(unsigned(OpenInterface.queryList(Lists.of(SensorPacket.DISTANCE, SensorPacket.ANGLE))))
                .containsExactly(149, 2, 19, 20);
        assertThat(unsigned(OpenInterface.stream(Lists.of(SensorPacket.BUMPS_WHEEL_DROPS, SensorPacket.OI_MODE))))
                .containsExactly(148, 2, 7, 35);
        assertThat(unsigned(OpenInterface.pauseResumeStream(false))).containsExactly(150, 0);
        assertThat(unsigned(OpenInterface.pauseResumeStream(true))).containsExactly(150, 1);
    }

    @Test
    void aStreamFrameOfTheSpecsVectorEncodesToIt() {
        SensorFrame frame = SensorFrame.builder().put(SensorPacket.CLIFF_FRONT_LEFT_SIGNAL, 0x0219)
                .put(SensorPacket.VIRTUAL_WALL, 0).build();
        assertThat(unsigned(OpenInterface.streamFrame(frame))).containsExactly(19, 5, 29, 2, 25, 13, 0, 163);
    }

    @Test
    void packetSizesFollowTheOpenInterface() {
        assertThat(SensorPacket.byId(7).size()).isEqualTo(1);
        for (int id : new int[] {19, 20, 22, 25, 26, 43, 44}) {
            assertThat(SensorPacket.byId(id).size()).as("packet %d", id).isEqualTo(2);
        }
        assertThat(SensorPacket.byId(35).size()).isEqualTo(1);
        assertThat(SensorPacket.byId(0)).as("group packets are not single packets").isNull();
        assertThat(SensorPacket.byId(59)).isNull();
        assertThat(SensorPacket.DISTANCE.signed()).isTrue();
        assertThat(SensorPacket.VOLTAGE.signed()).isFalse();
    }

    @Test
    void sixteenBitValuesAreBigEndianTwosComplement() {
        byte[] data = new byte[2];
        SensorPacket.DISTANCE.encode(-200, data, 0);
        assertThat(unsigned(data)).containsExactly(255, 56);
        assertThat(SensorPacket.DISTANCE.decode(data, 0)).isEqualTo(-200);
        SensorPacket.VOLTAGE.encode(65000, data, 0);
        assertThat(SensorPacket.VOLTAGE.decode(data, 0)).isEqualTo(65000);
        SensorPacket.DISTANCE.encode(40000, data, 0);
        assertThat(SensorPacket.DISTANCE.decode(data, 0)).as("clamped").isEqualTo(32767);
        SensorPacket.LEFT_ENCODER_COUNTS.encode(32768, data, 0);
        assertThat(SensorPacket.LEFT_ENCODER_COUNTS.decode(data, 0)).as("a counter wraps").isEqualTo(-32768);
        assertThat(OpenInterface.int16((byte) 0x80, (byte) 0x00)).isEqualTo(-32768);
    }

    /** What the driver writes for each of the tracker's commands. */
    @Test
    void theDriverMapsTheTrackersCommandsOntoDrive() {
        ByteArrayOutputStream wire = new ByteArrayOutputStream();
        CreateDriver driver = new CreateDriver(InputStream.nullInputStream(), wire,
                new CreateKinematics(CreateKinematics.CREATE_1_AXLE_MM));
        driver.motion().curve(-200, 500);
        assertThat(unsigned(take(wire))).containsExactly(137, 255, 56, 1, 244);
        driver.motion().straight(900);
        assertThat(unsigned(take(wire))).containsExactly(137, 1, 244, 128, 0);
        // 1 rad/s in place: each wheel at 129 mm/s.
        driver.motion().turn(1.0);
        assertThat(unsigned(take(wire))).containsExactly(137, 0, 129, 0, 1);
        driver.motion().turn(-1.0);
        assertThat(unsigned(take(wire))).containsExactly(137, 0, 129, 255, 255);
        driver.motion().turn(-100);
        assertThat(unsigned(take(wire))).as("clamped to 500 mm/s per wheel").containsExactly(137, 1, 244, 255, 255);
        // At radius 200 the outer wheel runs 1.645 times faster than the centre: 500 / 1.645 = 304 mm/s.
        driver.motion().curve(500, 200);
        assertThat(unsigned(take(wire))).containsExactly(137, 1, 48, 0, 200);
        driver.motion().curve(100, 9000);
        assertThat(unsigned(take(wire))).containsExactly(137, 0, 100, 7, 208);
        driver.motion().stop();
        assertThat(unsigned(take(wire))).containsExactly(137, 0, 0, 128, 0);
        driver.motion().startSafe();
        assertThat(unsigned(take(wire))).containsExactly(128, 131);
    }

    private static byte[] take(ByteArrayOutputStream wire) {
        byte[] bytes = wire.toByteArray();
        wire.reset();
        return Arrays.copyOf(bytes, bytes.length);
    }
}
