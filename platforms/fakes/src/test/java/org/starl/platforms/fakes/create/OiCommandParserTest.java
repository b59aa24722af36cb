package org.starl.platforms.fakes.create;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

class OiCommandParserTest {
    private final List<int[]> commands = new ArrayList<>();
    private final OiCommandParser parser = new OiCommandParser((command, length) -> {
        int[] whole = new int[length];
        for (int i = 0; i < length; i++) {
            whole[i] = command[i] & 0xff;
        }
        commands.add(whole);
    });

    private void send(int... bytes) {
        for (int b : bytes) {
            parser.accept(b);
        }
    }

    @Test
    void fixedLengthCommandsAreFramedByTheirOpcode() {
        send(128, 131, 137, 0, 200, 128, 0, 145, 0, 100, 255, 156);
        assertThat(commands).containsExactly(new int[] {128}, new int[] {131}, new int[] {137, 0, 200, 128, 0},
                new int[] {145, 0, 100, 255, 156});
    }

    @Test
    void aCommandMayArriveInPieces() {
        send(137, 0);
        assertThat(commands).isEmpty();
        send(200, 128);
        assertThat(commands).isEmpty();
        send(0);
        assertThat(commands).containsExactly(new int[] {137, 0, 200, 128, 0});
    }

    @Test
    void streamAndQueryListTakeAsManyIdsAsTheirCountSays() {
        send(148, 3, 7, 19, 20, 149, 1, 22, 142, 35);
        assertThat(commands).containsExactly(new int[] {148, 3, 7, 19, 20}, new int[] {149, 1, 22},
                new int[] {142, 35});
    }

    @Test
    void aSongWaitsForItsNotes() {
        send(140, 0, 2, 60, 32, 62);
        assertThat(commands).isEmpty();
        send(32, 141, 0);
        assertThat(commands).containsExactly(new int[] {140, 0, 2, 60, 32, 62, 32}, new int[] {141, 0});
    }

    @Test
    void aSongOfNoNotesIsWholeAtItsLength() {
        send(140, 1, 0, 128);
        assertThat(commands).containsExactly(new int[] {140, 1, 0}, new int[] {128});
    }

    @Test
    void aByteThatIsNoOpcodeIsSkippedAndCounted() {
        send(3, 250, 128, 0, 131, 7);
        assertThat(commands).as("7 is Reset").containsExactly(new int[] {128}, new int[] {131}, new int[] {7});
        assertThat(parser.bytesSkipped()).isEqualTo(3);
        assertThat(commands.stream().map(Arrays::toString)).doesNotContain("[3]", "[250]", "[0]");
    }
}
