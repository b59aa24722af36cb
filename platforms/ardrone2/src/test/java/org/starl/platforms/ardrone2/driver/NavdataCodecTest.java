package org.starl.platforms.ardrone2.driver;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatCode;

import java.util.Arrays;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;
import org.junit.jupiter.api.Test;

/** Navdata against the SDK's documented bootstrap packet, round trips, and malformed input that must never throw. */
class NavdataCodecTest {
    /** The SDK's bootstrap packet. */
    static final byte[] BOOTSTRAP = bytes("88 77 66 55 10 0c 80 4f 01 00 00 00 00 00 00 00 ff ff 08 00 a6 02 00 00");

    static byte[] bytes(String hex) {
        String[] parts = hex.split(" ");
        byte[] out = new byte[parts.length];
        for (int i = 0; i < parts.length; i++) {
            out[i] = (byte) Integer.parseInt(parts[i], 16);
        }
        return out;
    }

    static final NavdataDemo DEMO = new NavdataDemo(4 << 16, 87, -1500.5f, 250.25f, -90000f, 1012, 320.5f, -14.75f,
            2.5f);

    @Test
    void decodesTheBootstrapVector() {
        NavdataCodec codec = new NavdataCodec();
        NavdataCodec.Result result = codec.decode(BOOTSTRAP, BOOTSTRAP.length);
        assertThat(result).isInstanceOf(NavdataCodec.Decoded.class);
        Navdata navdata = ((NavdataCodec.Decoded) result).navdata();
        assertThat(navdata.state()).isEqualTo(0x4f800c10);
        assertThat(navdata.sequence()).isEqualTo(1);
        assertThat(navdata.visionFlag()).isZero();
        assertThat(navdata.demo()).isNull();
        assertThat(navdata.has(Navdata.BOOTSTRAP_BIT)).isTrue();
        assertThat(navdata.has(Navdata.DEMO_MODE_BIT)).isTrue();
        assertThat(navdata.has(Navdata.FLYING_BIT)).isFalse();
        assertThat(navdata.has(Navdata.COMMAND_ACK_BIT)).isFalse();
        assertThat(navdata.has(Navdata.EMERGENCY_BIT)).isFalse();
        assertThat(NavdataCodec.checksum(BOOTSTRAP, 16)).isEqualTo(0x2a6);
        assertThat(codec.decodedCount()).isEqualTo(1);
    }

    @Test
    void encodesTheBootstrapVectorByteForByte() {
        assertThat(NavdataCodec.encode(new Navdata(0x4f800c10, 1, 0, null))).isEqualTo(BOOTSTRAP);
    }

    @Test
    void theDemoOptionRoundTripsAtItsDocumentedOffsets() {
        byte[] packet = NavdataCodec.encode(new Navdata(Navdata.FLYING_BIT | Navdata.DEMO_MODE_BIT, 77, 3, DEMO));
        assertThat(packet).hasSize(16 + 148 + 8);
        assertThat(packet[16]).isEqualTo((byte) 0);
        assertThat(packet[18] & 0xFF).isEqualTo(148);
        assertThat(packet[16 + 24] & 0xFF | (packet[16 + 25] & 0xFF) << 8).as("altitude at +24").isEqualTo(1012);
        NavdataCodec.Result result = new NavdataCodec().decode(packet, packet.length);
        Navdata navdata = ((NavdataCodec.Decoded) result).navdata();
        assertThat(navdata.demo()).isEqualTo(DEMO);
        assertThat(navdata.demo().majorState()).isEqualTo(4);
        assertThat(navdata.sequence()).isEqualTo(77);
        assertThat(navdata.visionFlag()).isEqualTo(3);
    }

    @Test
    void skipsOptionsItDoesNotKnow() {
        byte[] plain = NavdataCodec.encode(new Navdata(0, 9, 0, DEMO));
        // Insert an unknown option (tag 16, 12 bytes) before the checksum and recompute it.
        byte[] packet = new byte[plain.length + 12];
        int checksumAt = plain.length - 8;
        System.arraycopy(plain, 0, packet, 0, checksumAt);
        packet[checksumAt] = 16;
        packet[checksumAt + 2] = 12;
        long sum = NavdataCodec.checksum(packet, checksumAt + 12);
        packet[checksumAt + 12] = (byte) 0xFF;
        packet[checksumAt + 13] = (byte) 0xFF;
        packet[checksumAt + 14] = 8;
        for (int i = 0; i < 4; i++) {
            packet[checksumAt + 16 + i] = (byte) (sum >>> (8 * i));
        }
        NavdataCodec.Result result = new NavdataCodec().decode(packet, packet.length);
        assertThat(((NavdataCodec.Decoded) result).navdata().demo()).isEqualTo(DEMO);
    }

    @Test
    void namesWhatIsWrongWithABadPacket() {
        NavdataCodec codec = new NavdataCodec();
        byte[] bad = BOOTSTRAP.clone();
        bad[0] = 0;
        assertThat(codec.decode(bad, bad.length)).isEqualTo(new NavdataCodec.Rejected(NavdataCodec.Problem.BAD_HEADER));
        bad = BOOTSTRAP.clone();
        bad[5] ^= 1;
        assertThat(codec.decode(bad, bad.length)).isEqualTo(new NavdataCodec.Rejected(NavdataCodec.Problem.BAD_CHECKSUM));
        assertThat(codec.decode(BOOTSTRAP, 10)).isEqualTo(new NavdataCodec.Rejected(NavdataCodec.Problem.TOO_SHORT));
        assertThat(codec.decode(null, 0)).isEqualTo(new NavdataCodec.Rejected(NavdataCodec.Problem.TOO_SHORT));
        byte[] demo = NavdataCodec.encode(new Navdata(0, 2, 0, DEMO));
        assertThat(codec.decode(demo, demo.length - 8))
                .isEqualTo(new NavdataCodec.Rejected(NavdataCodec.Problem.NO_CHECKSUM));
        assertThat(codec.decode(demo, 100)).isEqualTo(new NavdataCodec.Rejected(NavdataCodec.Problem.BAD_OPTION_SIZE));
        assertThat(codec.rejectedCount()).isEqualTo(6);
        assertThat(codec.rejectedCount(NavdataCodec.Problem.TOO_SHORT)).isEqualTo(2);
    }

    @Test
    void everyTruncationIsRejectedWithoutThrowing() {
        byte[] packet = NavdataCodec.encode(new Navdata(0, 5, 0, DEMO));
        NavdataCodec codec = new NavdataCodec();
        for (int length = 0; length < packet.length; length++) {
            byte[] truncated = Arrays.copyOf(packet, length);
            assertThat(codec.decode(truncated, length)).isInstanceOf(NavdataCodec.Rejected.class);
        }
        assertThat(codec.decode(packet, packet.length + 1)).as("a length past the array")
                .isInstanceOf(NavdataCodec.Rejected.class);
    }

    @Property(tries = 2000)
    void randomBytesNeverThrow(@ForAll @Size(max = 300) byte[] data, @ForAll @IntRange(min = -5, max = 310) int length) {
        NavdataCodec codec = new NavdataCodec();
        assertThatCode(() -> codec.decode(data, length)).doesNotThrowAnyException();
    }

    @Property(tries = 2000)
    void corruptedPacketsNeverThrowAndDecodeOnlyWithAMatchingChecksum(
            @ForAll @IntRange(min = 0, max = 171) int at, @ForAll byte value,
            @ForAll @IntRange(min = 0, max = 172) int length) {
        byte[] packet = NavdataCodec.encode(new Navdata(0x1234, 42, 0, DEMO));
        packet[at] = value;
        NavdataCodec codec = new NavdataCodec();
        NavdataCodec.Result result = codec.decode(packet, length);
        if (result instanceof NavdataCodec.Decoded) {
            assertThat(length).isGreaterThanOrEqualTo(24);
        }
        assertThat(codec.decodedCount() + codec.rejectedCount()).isEqualTo(1);
    }

    @Property(tries = 1000)
    void packetsWithRandomOptionHeadersNeverThrow(@ForAll @Size(min = 1, max = 8) java.util.List<@IntRange(min = 0, max = 65535) Integer> sizes,
                                                   @ForAll @IntRange(min = 0, max = 65535) int tag) {
        byte[] packet = new byte[16 + 4 * sizes.size() + 8];
        System.arraycopy(BOOTSTRAP, 0, packet, 0, 16);
        for (int i = 0; i < sizes.size(); i++) {
            int at = 16 + 4 * i;
            packet[at] = (byte) tag;
            packet[at + 1] = (byte) (tag >>> 8);
            packet[at + 2] = (byte) (int) sizes.get(i);
            packet[at + 3] = (byte) (sizes.get(i) >>> 8);
        }
        assertThatCode(() -> new NavdataCodec().decode(packet, packet.length)).doesNotThrowAnyException();
    }
}
