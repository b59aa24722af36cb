package org.starl.platforms.ardrone2.driver;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** AT commands byte for byte against the AR.Drone SDK's documented encoding, and the sequencer's packing. */
class AtCommandTest {

    @Test
    void floatArgumentsTravelAsTheirIeeeBits() {
        assertThat(AtCommand.floatBits(-0.8f)).isEqualTo(-1085485875);
        assertThat(AtCommand.floatBits(0.5f)).isEqualTo(1056964608);
        assertThat(AtCommand.floatBits(1.0f)).isEqualTo(1065353216);
        assertThat(AtCommand.floatBits(0f)).isZero();
    }

    @Test
    void refTakesOffLandsAndTogglesEmergency() {
        assertThat(AtCommand.takeOff().encode(5)).isEqualTo("AT*REF=5,290718208\r");
        assertThat(AtCommand.land().encode(6)).isEqualTo("AT*REF=6,290717696\r");
        assertThat(AtCommand.ref(AtCommand.REF_BASE | AtCommand.REF_EMERGENCY_BIT).encode(7))
                .isEqualTo("AT*REF=7,290717952\r");
    }

    @Test
    void pcmdCarriesTheFlagAndFourFloats() {
        assertThat(AtCommand.pcmd(1, -0.8f, 0.5f, 1.0f, 0f).encode(12))
                .isEqualTo("AT*PCMD=12,1,-1085485875,1056964608,1065353216,0\r");
        assertThat(AtCommand.hover().encode(13)).isEqualTo("AT*PCMD=13,0,0,0,0,0\r");
    }

    @Test
    void theOtherCommands() {
        assertThat(AtCommand.flatTrim().encode(1)).isEqualTo("AT*FTRIM=1\r");
        assertThat(AtCommand.comWatchdog().encode(2)).isEqualTo("AT*COMWDG=2\r");
        assertThat(AtCommand.config("general:navdata_demo", "TRUE").encode(3))
                .isEqualTo("AT*CONFIG=3,\"general:navdata_demo\",\"TRUE\"\r");
        assertThat(AtCommand.ctrl(5, 0).encode(4)).isEqualTo("AT*CTRL=4,5,0\r");
        assertThat(AtCommand.config("control:euler_angle_max", AtCommand.configFloat(Math.toRadians(12))).encode(8))
                .isEqualTo("AT*CONFIG=8,\"control:euler_angle_max\",\"0.209440\"\r");
    }

    @Test
    void theSequencerNumbersFromOneAndPacksWholeCommandsIntoDatagramsOfAtMost1024Bytes() {
        AtSequencer sequencer = new AtSequencer();
        List<AtCommand> commands = new ArrayList<>();
        for (int i = 0; i < 100; i++) {
            commands.add(AtCommand.pcmd(1, -0.8f, 0.5f, 1.0f, -0.25f));
        }
        List<byte[]> datagrams = sequencer.pack(commands);
        assertThat(datagrams.size()).isGreaterThan(1);
        StringBuilder expected = new StringBuilder();
        for (int i = 0; i < 100; i++) {
            expected.append(commands.get(i).encode(i + 1));
        }
        StringBuilder actual = new StringBuilder();
        for (byte[] datagram : datagrams) {
            assertThat(datagram.length).isLessThanOrEqualTo(AtSequencer.MAX_DATAGRAM_BYTES);
            String text = new String(datagram, StandardCharsets.US_ASCII);
            assertThat(text).startsWith("AT*").endsWith("\r");
            actual.append(text);
        }
        assertThat(actual.toString()).isEqualTo(expected.toString());
        assertThat(sequencer.nextSequence()).isEqualTo(101);
        // The next batch goes on counting.
        assertThat(new String(sequencer.pack(List.of(AtCommand.comWatchdog())).get(0), StandardCharsets.US_ASCII))
                .isEqualTo("AT*COMWDG=101\r");
    }

    @Test
    void severalCommandsShareADatagram() {
        AtSequencer sequencer = new AtSequencer();
        List<byte[]> datagrams = sequencer.pack(List.of(AtCommand.flatTrim(), AtCommand.takeOff(), AtCommand.hover()));
        assertThat(datagrams).hasSize(1);
        assertThat(new String(datagrams.get(0), StandardCharsets.US_ASCII))
                .isEqualTo("AT*FTRIM=1\rAT*REF=2,290718208\rAT*PCMD=3,0,0,0,0,0\r");
    }
}
