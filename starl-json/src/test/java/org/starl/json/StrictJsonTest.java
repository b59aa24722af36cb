package org.starl.json;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The strict tree reader: refusals at file:line:col and key path, in the project's words. */
class StrictJsonTest {
    private static final Path FILE = Paths.get("robot.json");
    private static final StrictJson<Refused> JSON = new StrictJson<>(new JsonReadLimits(4, 100, 20, 50, 1_000),
            Refused::new);

    @TempDir
    Path dir;

    /** A refusal as a format would throw it. */
    static final class Refused extends Exception {
        private static final long serialVersionUID = 1L;

        Refused(Path file, int line, int column, String keyPath, String message) {
            super(FileLocation.format(file, line, column, keyPath, message));
        }
    }

    private static JsonFields<Refused> fields(String text) throws Refused {
        return JSON.document(FILE, text, "a robot config").fields();
    }

    @Test
    void refusesWhatIsNotStrictJsonAtItsLineAndColumn() {
        assertThatThrownBy(() -> JSON.tree(FILE, "{\"a\": 1}\n// note\n"))
                .hasMessage("robot.json:2:1: invalid JSON: unexpected '/'");
        assertThatThrownBy(() -> JSON.tree(FILE, "{\"a\": 1} {\"b\": 2}"))
                .hasMessageStartingWith("robot.json:1:10: invalid JSON:");
        assertThatThrownBy(() -> JSON.tree(FILE, "{\"a\": 1,\n \"a\": 2}"))
                .hasMessageStartingWith("robot.json:2:5: invalid JSON: the key 'a' is given twice in one object");
        assertThatThrownBy(() -> JSON.tree(FILE, "{\"a\": [[[[[1]]]]]}"))
                .hasMessage("robot.json:1:10: a[0][0][0]: nests deeper than 4 levels");
        assertThatThrownBy(() -> JSON.document(FILE, "[]", "a robot config"))
                .hasMessage("robot.json:1:1: a robot config is a JSON object, not an array");
    }

    @Test
    void readsKeysByTypeAndRefusesEachAtItsValue() throws Refused {
        JsonFields<Refused> root = fields("{\"id\": 3,\n \"positions\": {\"port\": \"nine\", \"staleMs\": 2.5}}");
        assertThat(root.integer("id")).isEqualTo(3);
        JsonFields<Refused> positions = root.object("positions");
        assertThat(positions.path()).isEqualTo("positions");
        assertThat(positions.number("staleMs")).isEqualTo(2.5);
        assertThat(positions.optionalString("name")).isNull();
        assertThatThrownBy(() -> positions.integer("port"))
                .hasMessage("robot.json:2:24: positions.port: expected an integer, found \"nine\"");
        assertThatThrownBy(() -> positions.integer("staleMs"))
                .hasMessage("robot.json:2:43: positions.staleMs: expected an integer, found 2.5");
        assertThatThrownBy(() -> positions.string("name")).hasMessage("robot.json:2:15: positions.name: missing");
        assertThatThrownBy(() -> root.only("id")).hasMessage("robot.json:2:2: unknown key 'positions'; known keys "
                + "here: id");
        assertThatThrownBy(() -> positions.only("port")).hasMessage("robot.json:2:32: positions: unknown key "
                + "'staleMs'; known keys here: port");
    }

    @Test
    void readsAFileUnderItsSizeLimitAndAsUtf8() throws Exception {
        Path big = Files.writeString(dir.resolve("big.json"), "{\"a\": \"" + "x".repeat(200) + "\"}");
        assertThatThrownBy(() -> JSON.read(big, 100, "a robot config has at most %,d"))
                .hasMessage(big + ": the file has 209 bytes; a robot config has at most 100");
        Path latin1 = Files.write(dir.resolve("latin1.json"), "{\"a\":\n \"caf\u00e9\"}".getBytes(StandardCharsets.ISO_8859_1));
        assertThatThrownBy(() -> JSON.read(latin1, 100, "at most %,d"))
                .hasMessageStartingWith(latin1 + ":2:6: the file is not UTF-8 text: byte 0xE9");
        assertThatThrownBy(() -> JSON.read(dir.resolve("none.json"), 100, "at most %,d"))
                .hasMessage(dir.resolve("none.json") + ": no such file");
    }
}
