package org.starl.platforms.fakes.ardrone2;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.util.List;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.FloatRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.starl.platforms.ardrone2.driver.AtCommand;

/** The fake drone's parser reads back what the driver's AT commands encode, and skips what does not parse. */
class AtParserTest {

    @Property(tries = 300)
    void theParserReadsBackWhatWasEncoded(@ForAll @IntRange(min = 0, max = 1) int flag,
                                          @ForAll @FloatRange(min = -1, max = 1) float roll,
                                          @ForAll @FloatRange(min = -1, max = 1) float pitch,
                                          @ForAll @FloatRange(min = -1, max = 1) float gaz,
                                          @ForAll @FloatRange(min = -1, max = 1) float yaw,
                                          @ForAll @IntRange(min = 1, max = 1_000_000) int sequence) {
        AtCommand pcmd = AtCommand.pcmd(flag, roll, pitch, gaz, yaw);
        String text = pcmd.encode(sequence) + AtCommand.config("a:b", "x,y").encode(sequence + 1L);
        byte[] bytes = text.getBytes(StandardCharsets.US_ASCII);
        AtParser parser = new AtParser();
        List<AtParser.Parsed> parsed = parser.parse(bytes, bytes.length);
        assertThat(parsed).hasSize(2);
        AtParser.Parsed first = parsed.get(0);
        assertThat(first.name()).isEqualTo("PCMD");
        assertThat(first.sequence()).isEqualTo(sequence);
        assertThat(first.intArgument(0)).isEqualTo(flag);
        assertThat(first.floatArgument(1)).isEqualTo(roll);
        assertThat(first.floatArgument(2)).isEqualTo(pitch);
        assertThat(first.floatArgument(3)).isEqualTo(gaz);
        assertThat(first.floatArgument(4)).isEqualTo(yaw);
        assertThat(parsed.get(1).arguments()).containsExactly("a:b", "x,y");
        assertThat(parser.malformedCount()).isZero();
    }

    @Test
    void theParserSkipsGarbage() {
        byte[] bytes = "AT*REF=1,290718208\rnonsense\rAT*PCMD=x,1\rAT*CONFIG=3,\"open\r\rAT*FTRIM=4\r"
                .getBytes(StandardCharsets.US_ASCII);
        AtParser parser = new AtParser();
        List<AtParser.Parsed> parsed = parser.parse(bytes, bytes.length);
        assertThat(parsed).extracting(AtParser.Parsed::name).containsExactly("REF", "FTRIM");
        assertThat(parser.malformedCount()).isEqualTo(3);
    }
}
