package org.starl.sim.trace;

import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.io.OutputStream;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.stream.Stream;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.starl.sim.check.Trace;

/**
 * Hostile traces, read by both readers (the checker's and the plots' and replay's): each is
 * refused quickly with the line, the column and the field, and a huge one before it is read.
 */
class TraceLinesTest {
    private static final Duration QUICKLY = Duration.ofSeconds(20);
    private static final String ROBOT = "{\"id\":0,\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":165,"
            + "\"dims\":2}";
    private static final String POS = "{\"ev\":\"pos\",\"t\":1,\"robot\":0,\"x\":10,\"y\":20,\"z\":0,\"yaw\":0}";

    @TempDir
    Path dir;

    /** A reader of traces: both must refuse the same traces with the same message. */
    interface Reader {
        void read(Path file) throws TraceFormatException;
    }

    static Stream<Arguments> readers() {
        return Stream.of(Arguments.of("check", (Reader) file -> Trace.read(file)),
                Arguments.of("plot and replay", (Reader) file -> RecordedRun.read(file)));
    }

    private static String header(String robot) {
        return "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"s\",\"seed\":1,\"robots\":[" + robot + "]}";
    }

    private Path write(String... lines) throws IOException {
        Path file = dir.resolve("t.jsonl");
        Files.writeString(file, String.join("\n", lines) + "\n");
        return file;
    }

    private static void refused(Reader reader, Path file, String expected) {
        assertTimeoutPreemptively(QUICKLY, () -> assertThatThrownBy(() -> reader.read(file))
                .isInstanceOf(TraceFormatException.class).hasMessage(file + expected));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void headerValuesOutsideTheirRangesAreRefusedAtTheField(String name, Reader reader) throws IOException {
        refused(reader, write(header(ROBOT.replace("\"dtS\":1", "\"dtS\":0")), POS),
                ":1:124: robots[0].dtS: must be a positive number of seconds, at most 10,000,000, not 0");
        refused(reader, write(header(ROBOT.replace("\"dtS\":1", "\"dtS\":-1")), POS),
                ":1:124: robots[0].dtS: must be a positive number of seconds, at most 10,000,000, not -1");
        refused(reader, write(header(ROBOT.replace("\"qdMm\":50", "\"qdMm\":-1")), POS),
                ":1:115: robots[0].qdMm: must be a positive number of millimetres, at most 1,000,000,000, not -1");
        refused(reader, write(header(ROBOT.replace("\"dims\":2", "\"dims\":0")), POS),
                ":1:148: robots[0].dims: must be 2 (a ground robot) or 3 (an aircraft), not 0");
        refused(reader, write(header(ROBOT.replace("\"dims\":2", "\"dims\":7")), POS),
                ":1:148: robots[0].dims: must be 2 (a ground robot) or 3 (an aircraft), not 7");
        refused(reader, write(header(ROBOT.replace("\"radiusMm\":165", "\"radiusMm\":0")), POS),
                ":1:137: robots[0].radiusMm: must be a positive number of millimetres, at most 1,000,000,000, not 0");
        refused(reader, write(header(ROBOT + "," + ROBOT), POS),
                ":1:157: robots[1].id: robot 0 is listed twice");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void aNumberTooLargeToBeFiniteIsRefusedWhereverItIs(String name, Reader reader) throws IOException {
        refused(reader, write(header(ROBOT), POS.replace("\"x\":10", "\"x\":1e400")),
                ":2:33: x: a number too large to be finite; every number of a trace is finite");
        refused(reader, write(header(ROBOT), POS, "{\"ev\":\"log\",\"t\":2,\"robot\":0,\"text\":\"hi\",\"extra\":[1,-2e999]}"),
                ":3:52: extra[1]: a number too large to be finite; every number of a trace is finite");
        refused(reader, write(header(ROBOT.replace("\"qdMm\":50", "\"qdMm\":1e400"))),
                ":1:115: robots[0].qdMm: a number too large to be finite; every number of a trace is finite");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void aByteThatIsNotUtf8IsRefusedAtItsLineAndColumn(String name, Reader reader) throws IOException {
        Path file = dir.resolve("t.jsonl");
        try (OutputStream out = Files.newOutputStream(file)) {
            out.write((header(ROBOT) + "\n" + POS + "\n{\"ev\":\"log\",\"t\":2,\"robot\":0,\"text\":\"é").getBytes(
                    StandardCharsets.UTF_8));
            out.write(0xff);
            out.write("\"}\n".getBytes(StandardCharsets.UTF_8));
        }
        refused(reader, file, ":3:38: not UTF-8 text: byte 0xff cannot start or continue a character here");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void anEmptyTraceSaysSo(String name, Reader reader) throws IOException {
        String expected = ": the trace is empty (expected a header line {\"ev\": \"meta\", ...})";
        refused(reader, write(""), expected);
        refused(reader, write("", "   ", ""), expected);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void aTraceLargerThanOneGibibyteIsRefusedFromItsSizeBeforeItIsRead(String name, Reader reader) throws IOException {
        Path file = dir.resolve("t.jsonl");
        try (RandomAccessFile huge = new RandomAccessFile(file.toFile(), "rw")) {
            huge.setLength(TraceLines.MAX_FILE_BYTES + 1);
        }
        refused(reader, file, ": the trace has 1,073,741,825 bytes; a trace has at most 1,073,741,824 (1 GiB)");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void aHeaderOfMoreThanTenThousandRobotsIsRefusedBeforeTheyAreBuilt(String name, Reader reader) throws IOException {
        StringBuilder robots = new StringBuilder();
        for (int i = 0; i <= TraceHeader.MAX_ROBOTS; i++) {
            robots.append(i == 0 ? "" : ",").append(ROBOT.replace("\"id\":0", "\"id\":" + i));
        }
        Path file = write(header(robots.toString()), POS);
        String text = Files.readString(file);
        int column = text.indexOf("{\"id\":10000,") + 1;
        refused(reader, file, ":1:" + column + ": robots: more than 10,000 robots; a trace has at most 10,000");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void aHeaderOfTenMillionRobotsIsRefusedByTheLengthOfItsLine(String name, Reader reader) throws IOException {
        // 10 million empty robots: 30 MB on one line, refused while it is read, before it is parsed.
        Path file = dir.resolve("t.jsonl");
        try (OutputStream out = Files.newOutputStream(file)) {
            out.write("{\"ev\":\"meta\",\"scenario\":\"s\",\"seed\":1,\"robots\":[{}".getBytes(StandardCharsets.UTF_8));
            byte[] more = ",{}".repeat(100_000).getBytes(StandardCharsets.UTF_8);
            for (int i = 0; i < 100; i++) {
                out.write(more);
            }
            out.write("]}\n".getBytes(StandardCharsets.UTF_8));
        }
        refused(reader, file, ":1: the line is longer than 16,777,216 bytes; a trace line has at most that (16 MiB)");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void aLineNestingTooDeepIsRefusedWhereItGoesTooDeep(String name, Reader reader) throws IOException {
        String deep = "[".repeat(40) + "]".repeat(40);
        refused(reader, write(header(ROBOT), "{\"ev\":\"log\",\"t\":1,\"robot\":0,\"value\":" + deep + "}"),
                ":2:68: value" + "[0]".repeat(31) + ": nests deeper than 32 levels");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void aRobotIdBeyondAnIntIsNotTakenForAnother(String name, Reader reader) throws IOException {
        refused(reader, write(header(ROBOT), POS.replace("\"robot\":0", "\"robot\":4294967296")),
                ":2:27: robot: robot 4294967296 is not in the header");
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("readers")
    void anEventBothReadersReadIsRefusedByBothAlike(String name, Reader reader) throws IOException {
        // One reader behind both: the plots no longer take "yes" for false, nor a line without its event.
        refused(reader, write(header(ROBOT), POS,
                        "{\"ev\":\"flags\",\"t\":2,\"robot\":0,\"active\":\"yes\",\"done\":false,\"failed\":false}"),
                ":3:40: active: must be true or false");
        refused(reader, write(header(ROBOT), POS.replace("\"robot\":0", "\"robot\":\"zero\"")),
                ":2:27: robot: must be an integer");
        refused(reader, write(header(ROBOT), POS.replace("\"ev\":\"pos\",", "")), ":2: missing field 'ev'");
    }
}
