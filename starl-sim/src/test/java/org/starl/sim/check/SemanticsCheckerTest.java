package org.starl.sim.check;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.starl.sim.check.HandWrittenTrace.call;
import static org.starl.sim.check.HandWrittenTrace.end;
import static org.starl.sim.check.HandWrittenTrace.flags;
import static org.starl.sim.check.HandWrittenTrace.header;
import static org.starl.sim.check.HandWrittenTrace.pos;
import static org.starl.sim.check.HandWrittenTrace.stopped;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Hand-written traces, each breaking (or keeping) one property. q_d 50 mm, d_t 0.5 s, in the plane. */
class SemanticsCheckerTest {
    private static final String HEADER = header(1);
    private static final String WALL = "[{\"type\":\"box\",\"min\":[2300,0,0],\"max\":[2700,2000,3000]}]";

    @TempDir
    Path dir;

    private List<Violation> check(String... lines) throws Exception {
        return new SemanticsChecker().check(Trace.read(write(lines)));
    }

    private Path write(String... lines) throws IOException {
        Path file = dir.resolve("trace.jsonl");
        Files.writeString(file, HEADER + "\n" + String.join("\n", lines) + "\n");
        return file;
    }

    @Test
    void aFaithfulRunHasNoViolation() throws Exception {
        assertThat(check(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false), pos(2, 500, 0),
                pos(3, 990, 0), flags(3.5, false, true, false), end(5))).isEmpty();
    }

    @Test
    void doneWithoutReachBreaksD1() throws Exception {
        assertThat(check(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(2, false, true, false), end(5)))
                .extracting(Violation::property).containsExactly("D1");
    }

    @Test
    void reachThatPersistsWithoutDoneBreaksD2() throws Exception {
        List<Violation> violations = check(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(2, 1000, 10), end(5));
        assertThat(violations).extracting(Violation::property).containsExactly("D2");
        assertThat(violations.get(0).t()).isEqualTo(2.5);
        assertThat(violations.get(0).toString()).startsWith("robot 0: D2 at 2.5 s: the robot stayed within q_d");
    }

    @Test
    void aSpellTooCloseToTheEndIsNotJudged() throws Exception {
        assertThat(check(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false), pos(4.2, 1000, 10),
                end(4.9))).isEmpty();
    }

    @Test
    void theProgramsStopEndsTheSegment() throws Exception {
        // A robot stopped while it closes in on the target (a drone landing after starl run is
        // interrupted): its controller sets no flag after the stop, so only the spell before it is judged.
        String[] stoppedEarly = {pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
            pos(2, 1000, 10), stopped(2.2), pos(3, 1000, 12), end(5)};
        assertThat(check(stoppedEarly)).isEmpty();
        String[] withoutTheStop = {pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
            pos(2, 1000, 10), pos(3, 1000, 12), end(5)};
        assertThat(check(withoutTheStop)).extracting(Violation::property).containsExactly("D2");
        // A spell completed, with the slack to spare, before the stop still needed done.
        assertThat(check(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false), pos(2, 1000, 10),
                stopped(3.1), end(5))).extracting(Violation::property).containsExactly("D2");
        // Within the slack of the stop it is not judged, as within the slack of the trace's end.
        assertThat(check(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false), pos(2, 1000, 10),
                stopped(2.9), end(5))).isEmpty();
    }

    @Test
    void failedWithoutCrossedBreaksF1AndCrossedThatPersistsBreaksF2() throws Exception {
        assertThat(check(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                flags(2, false, false, true), end(5))).extracting(Violation::property).containsExactly("F1");
        assertThat(check(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false), pos(2, 2280, 500),
                end(5))).extracting(Violation::property).containsExactly("F2");
    }

    @Test
    void activeAfterDoneBreaksA1() throws Exception {
        assertThat(check(pos(0, 1000, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(1.6, false, true, false), flags(2, true, false, false), end(5)))
                .extracting(Violation::property).contains("A1");
    }

    @Test
    void aNewCallStartsANewSegment() throws Exception {
        assertThat(check(pos(0, 1000, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(1.6, false, true, false), call(2, 3000, 0, "[]"), flags(2, true, false, false),
                pos(3, 2000, 0), end(5))).isEmpty();
    }

    @Test
    void unreadableTracesNameTheLine() throws IOException {
        Path file = write(pos(0, 0, 0), "{\"ev\":\"pos\",\"t\":1,\"robot\":0,\"x\":\"far\",\"y\":0,\"z\":0}");
        assertThatThrownBy(() -> Trace.read(file)).hasMessage(file + ":3:33: x: must be a number");
        Path broken = write("{\"ev\": ");
        assertThatThrownBy(() -> Trace.read(broken)).hasMessageStartingWith(broken + ":2:8: not a JSON object");
        Path headless = dir.resolve("headless.jsonl");
        Files.writeString(headless, pos(0, 0, 0) + "\n");
        assertThatThrownBy(() -> Trace.read(headless)).hasMessageContaining(":1: the first line must be the header");
    }
}
