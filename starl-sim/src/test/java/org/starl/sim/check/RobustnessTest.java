package org.starl.sim.check;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.starl.sim.check.HandWrittenTrace.call;
import static org.starl.sim.check.HandWrittenTrace.end;
import static org.starl.sim.check.HandWrittenTrace.flags;
import static org.starl.sim.check.HandWrittenTrace.header;
import static org.starl.sim.check.HandWrittenTrace.pos;
import static org.starl.sim.check.HandWrittenTrace.variable;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Hand-written traces for each robustness value, both signs and the boundaries; q_d 50 mm, d_t
 * 0.5 s, in the plane, the checker's default slack of 0.5 s. Every trace is also checked: each of
 * D1 to A1 is negative exactly when the checker reports it.
 */
class RobustnessTest {
    private static final String HEADER = header(1);
    private static final String WALL = "[{\"type\":\"box\",\"min\":[2300,0,0],\"max\":[2700,2000,3000]}]";
    private static final List<String> PROPERTIES = List.of("D1", "D2", "F1", "F2", "A1");

    @TempDir
    Path dir;

    private Path write(String header, String... lines) throws IOException {
        Path file = dir.resolve("trace.jsonl");
        Files.writeString(file, header + "\n" + String.join("\n", lines) + "\n");
        return file;
    }

    private RobustnessReport measure(String... lines) throws Exception {
        return measure(RobustnessGoal.NONE, lines);
    }

    private RobustnessReport measure(RobustnessGoal goal, String... lines) throws Exception {
        return measureWith(HEADER, goal, lines);
    }

    /** The report, after checking that D1 to A1 agree in sign with the checker's verdict. */
    private RobustnessReport measureWith(String header, RobustnessGoal goal, String... lines) throws Exception {
        Path file = write(header, lines);
        RobustnessReport report = Robustness.measure(file, goal, SemanticsChecker.DEFAULT_SLACK_S);
        List<Violation> violations = new SemanticsChecker().check(Trace.read(file));
        for (String property : PROPERTIES) {
            boolean reported = violations.stream().anyMatch(v -> v.property().equals(property));
            assertThat(report.value(property) < 0).as(property + " in " + report + " against " + violations)
                    .isEqualTo(reported);
        }
        assertThat(report.names()).isEqualTo(Robustness.names(goal));
        return report;
    }

    @Test
    void aFaithfulRunHoldsEverywhereAndWhatItNeverDidIsVacuous() throws Exception {
        RobustnessReport report = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(2, 500, 0), pos(3, 990, 0), flags(3.5, false, true, false), end(5));
        // Within 10 mm of the target before done: 50.001 - 10.
        assertThat(report.value("D1")).isCloseTo(40.001, within(1e-9));
        RobustnessValue d1 = report.find("D1").orElseThrow();
        assertThat(d1.unit()).isEqualTo("mm");
        assertThat(d1.robot()).isZero();
        assertThat(d1.tS()).isEqualTo(3.5);
        assertThat(d1.why()).contains("came within 10.000 mm of the target");
        // done is set at the end of the segment: D2 cannot fail there.
        assertThat(report.value("D2")).isPositive().isInfinite();
        assertThat(report.value("F1")).isPositive().isInfinite();
        assertThat(report.find("F1").orElseThrow().why()).startsWith("vacuous: no robot set failed");
        assertThat(report.find("F1").orElseThrow().robot()).isEqualTo(-1);
        assertThat(report.find("F1").orElseThrow().tS()).isNaN();
        assertThat(report.value("F2")).isPositive().isInfinite();
        assertThat(report.value("A1")).isEqualTo(1);
        assertThat(report.value("unsafeClearance")).isPositive().isInfinite();
        assertThat(report.value("smallestGap")).isPositive().isInfinite();
        assertThat(report.value("unsafeDwell")).isPositive().isInfinite();
        assertThat(report.names()).containsExactly("D1", "D2", "F1", "F2", "A1", "unsafeClearance", "unsafeDwell",
                "smallestGap");
    }

    @Test
    void doneFarFromTheTargetIsANegativeD1OfHowFar() throws Exception {
        RobustnessReport report = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(1.5, 400, 0), flags(2, false, true, false), pos(3, 1000, 0), end(5));
        // The closest approach before done was 600 mm; coming later does not count.
        assertThat(report.value("D1")).isCloseTo(50.001 - 600, within(1e-9));
        assertThat(report.find("D1").orElseThrow().tS()).isEqualTo(2);
    }

    @Test
    void d1AtExactlyQdPlusTheRoundingHoldsWithZeroAndJustBeyondFails() throws Exception {
        double edge = 50 + 0.001;
        RobustnessReport atEdge = measure(pos(0, 1000, edge), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(2, false, true, false), end(5));
        assertThat(atEdge.value("D1")).isZero();
        RobustnessReport beyond = measure(pos(0, 1000, Math.nextUp(edge)), call(1, 1000, 0, "[]"),
                flags(1, true, false, false), flags(2, false, true, false), end(5));
        assertThat(beyond.value("D1")).isNegative().isGreaterThan(-1e-12);
    }

    @Test
    void theStateAtTheCallCountsForD1ButNotItsFlags() throws Exception {
        // Done from the previous segment is still set when the second call completes: not a D1 of the second.
        RobustnessReport report = measure(pos(0, 1000, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(1.6, false, true, false), call(2, 3000, 0, "[]"), flags(2, true, false, false),
                pos(3, 2000, 0), end(5));
        assertThat(report.value("D1")).isCloseTo(50.001, within(1e-9));
    }

    @Test
    void reachThatPersistsWithoutDoneIsANegativeD2() throws Exception {
        RobustnessReport report = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(2, 1000, 10), end(5));
        // A 3 s spell from 2 s: max(0.5 - 3, 2 + 0.5 + 0.5 - 5) = -2.
        assertThat(report.value("D2")).isCloseTo(-2, within(1e-9));
        RobustnessValue d2 = report.find("D2").orElseThrow();
        assertThat(d2.unit()).isEqualTo("s");
        assertThat(d2.tS()).isEqualTo(2.5);
    }

    @Test
    void aSpellShortOfDtIsAPositiveD2OfWhatWasMissing() throws Exception {
        RobustnessReport report = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(2, 1000, 10), pos(2.3, 0, 0), pos(3, 1000, 10), pos(3.4, 0, 0), end(5));
        // Spells of 0.3 s and 0.4 s: the longer is 0.1 s short.
        assertThat(report.value("D2")).isCloseTo(0.1, within(1e-9));
        assertThat(report.find("D2").orElseThrow().tS()).isEqualTo(3.5);
    }

    @Test
    void aSpellTooCloseToTheEndIsAPositiveD2OfHowLate() throws Exception {
        RobustnessReport report = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(4.2, 1000, 10), end(4.9));
        // Reached d_t at 4.7 s; judged only if 4.7 + 0.5 <= 4.9.
        assertThat(report.value("D2")).isCloseTo(0.3, within(1e-9));
    }

    @Test
    void aSpellOfExactlyDtExactlySlackBeforeTheEndIsAViolationJustBelowZero() throws Exception {
        // The checker's comparisons are >= d_t and <= the end: exactly on both is a violation.
        RobustnessReport exact = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(2, 1000, 10), pos(2.5, 0, 0), end(3));
        assertThat(exact.value("D2")).isEqualTo(-Double.MIN_VALUE);
        RobustnessReport slackExact = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(2, 1000, 10), end(3));
        assertThat(slackExact.value("D2")).isEqualTo(-Double.MIN_VALUE);
        RobustnessReport aMillisecondShort = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"),
                flags(1, true, false, false), pos(2, 1000, 10), end(2.999));
        assertThat(aMillisecondShort.value("D2")).isCloseTo(0.001, within(1e-9));
    }

    @Test
    void reachIsJudgedStrictlyForD2() throws Exception {
        // 49.9995 mm from the target is within q_d but not within q_d - 0.001: no spell.
        RobustnessReport report = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                pos(2, 1000, 49.9995), end(5));
        assertThat(report.value("D2")).isPositive().isInfinite();
    }

    @Test
    void doneClearedWithoutANewCallIsANegativeD2OfHowLongItWasCleared() throws Exception {
        RobustnessReport report = measure(pos(0, 1000, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(1.6, false, true, false), flags(2, false, false, false), flags(2.25, false, true, false), end(5));
        assertThat(report.value("D2")).isCloseTo(-0.25, within(1e-9));
        assertThat(report.find("D2").orElseThrow().tS()).isEqualTo(2);
        assertThat(report.find("D2").orElseThrow().why()).contains("cleared done at 2.000 s");
        // Cleared and set again at the same moment: still a violation, of at least a millisecond.
        RobustnessReport instant = measure(pos(0, 1000, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(1.6, false, true, false), flags(2, false, false, false), flags(2, false, true, false), end(5));
        assertThat(instant.value("D2")).isEqualTo(-Robustness.CLEARED_S);
    }

    @Test
    void failedFarFromTheUnsafeSetIsANegativeF1AndAStayNearItANegativeF2() throws Exception {
        RobustnessReport f1 = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                flags(2, false, false, true), end(5));
        // 2300 mm from the wall.
        assertThat(f1.value("F1")).isCloseTo(50.001 - 2300, within(1e-9));
        RobustnessReport f2 = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2280, 500), end(5));
        assertThat(f2.value("F2")).isCloseTo(-2, within(1e-9));
        assertThat(f2.find("F2").orElseThrow().why()).contains("of the unsafe set");
        RobustnessReport kept = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2280, 500), flags(2.5, false, false, true), end(5));
        assertThat(kept.value("F1")).isCloseTo(50.001 - 20, within(1e-9));
        assertThat(kept.value("F2")).isPositive().isInfinite();
    }

    @Test
    void activeAfterDoneIsMinusOneForA1() throws Exception {
        RobustnessReport report = measure(pos(0, 1000, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(1.6, false, true, false), flags(2, true, false, false), end(5));
        assertThat(report.value("A1")).isEqualTo(-1);
        assertThat(report.find("A1").orElseThrow().tS()).isEqualTo(2);
        RobustnessReport noCall = measure(pos(0, 1000, 0), end(5));
        assertThat(noCall.value("A1")).isPositive().isInfinite();
    }

    @Test
    void unsafeClearanceIsTheClosestApproachToTheUnsafeSetLessQd() throws Exception {
        RobustnessReport clear = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2200, 500), pos(3, 1000, 0), end(5));
        assertThat(clear.value("unsafeClearance")).isCloseTo(50, within(1e-9));
        assertThat(clear.find("unsafeClearance").orElseThrow().tS()).isEqualTo(2);
        RobustnessReport close = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2280, 500), pos(2.2, 1000, 0), end(5));
        assertThat(close.value("unsafeClearance")).isCloseTo(-30, within(1e-9));
        RobustnessReport atQd = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2250, 500), pos(2.2, 1000, 0), end(5));
        assertThat(atQd.value("unsafeClearance")).isZero();
    }

    @Test
    void unsafeDwellIsDtLessTheLongestSpellWithinQdOfTheUnsafeSet() throws Exception {
        // d_t is 0.5 s; the wall's face is at x = 2300, so x = 2260 is 40 mm from it, within q_d.
        RobustnessReport never = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2200, 500), end(5));
        // 100 mm from the wall, 50.001 mm beyond q_d - 0.001: 1 ms per mm on top of d_t.
        assertThat(never.value("unsafeDwell")).isCloseTo(0.5 + 0.050001, within(1e-9));
        assertThat(never.find("unsafeDwell").orElseThrow().why()).contains("never came within");
        RobustnessReport brief = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2260, 500), pos(2.2, 1000, 0), pos(3, 2260, 500), pos(3.4, 1000, 0), end(5));
        assertThat(brief.value("unsafeDwell")).isCloseTo(0.1, within(1e-9));
        assertThat(brief.find("unsafeDwell").orElseThrow().tS()).isEqualTo(3);
        RobustnessReport exactly = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2260, 500), pos(2.5, 1000, 0), end(5));
        assertThat(exactly.value("unsafeDwell")).isZero();
        // A spell still going at the end of the trace lasts until the end.
        RobustnessReport stuck = measure(pos(0, 0, 0), call(1, 1000, 0, WALL), flags(1, true, false, false),
                pos(2, 2260, 500), flags(3, false, false, true), end(5));
        assertThat(stuck.value("unsafeDwell")).isCloseTo(-2.5, within(1e-9));
        RobustnessReport noUnsafeSet = measure(pos(0, 0, 0), call(1, 1000, 0, "[]"), pos(2, 2260, 500), end(5));
        assertThat(noUnsafeSet.value("unsafeDwell")).isPositive().isInfinite();
    }

    @Test
    void smallestGapIsTheGapReportsAndNegativeForAnOverlap() throws Exception {
        RobustnessReport apart = measureWith(header(2), RobustnessGoal.NONE, pos(0, 0, 0, 0), pos(1, 0, 1000, 0),
                pos(0, 1, 600, 0), end(2));
        // 400 mm between centres, radii 150 each.
        assertThat(apart.value("smallestGap")).isCloseTo(100, within(1e-9));
        assertThat(apart.find("smallestGap").orElseThrow().why()).contains("robots 0 and 1");
        RobustnessReport overlapping = measureWith(header(2), RobustnessGoal.NONE, pos(0, 0, 0, 0),
                pos(1, 0, 1000, 0), pos(0, 1, 720, 0), end(2));
        assertThat(overlapping.value("smallestGap")).isCloseTo(-20, within(1e-9));
        assertThat(overlapping.find("smallestGap").orElseThrow().why())
                .isEqualTo("the bodies of robots 0 and 1 overlapped by 20.000 mm at 1.000 s");
    }

    @Test
    void goalSlackIsTheDeadlineLessTheTimeAllWereDone() throws Exception {
        RobustnessGoal goal = new RobustnessGoal(10.0, Map.of());
        assertThat(measure(goal, pos(0, 0, 0), end(8, "allDone")).value("goalSlack")).isCloseTo(2, within(1e-9));
        assertThat(measure(goal, pos(0, 0, 0), end(10, "allDone")).value("goalSlack")).isZero();
        assertThat(measure(goal, pos(0, 0, 0), end(12, "allDone")).value("goalSlack")).isCloseTo(-2, within(1e-9));
        // Not all done: negative however early it stopped.
        RobustnessReport timeLimit = measure(goal, pos(0, 0, 0), end(8, "until"));
        assertThat(timeLimit.value("goalSlack")).isEqualTo(-Robustness.NOT_DONE_S);
        assertThat(timeLimit.find("goalSlack").orElseThrow().why()).contains("the run ended by 'until'");
        assertThat(measure(goal, pos(0, 0, 0), end(15, "interrupted")).value("goalSlack")).isCloseTo(-5, within(1e-9));
        RobustnessReport cut = measure(goal, pos(0, 0, 0), pos(9, 0, 0));
        assertThat(cut.value("goalSlack")).isNegative();
        assertThat(cut.find("goalSlack").orElseThrow().why()).contains("no end line");
        assertThat(cut.names()).containsExactly("D1", "D2", "F1", "F2", "A1", "unsafeClearance", "unsafeDwell",
                "smallestGap", "goalSlack");
    }

    @Test
    void aWantedVariableIsMinusTheWorstRobotsDistanceFromItsFinalValue() throws Exception {
        Map<String, Double> wanted = new LinkedHashMap<>();
        wanted.put("leg", 2.0);
        wanted.put("arrived", 1.0);
        RobustnessGoal goal = new RobustnessGoal(null, wanted);
        RobustnessReport report = measureWith(header(2), goal, variable(0, 0, "leg", "0"),
                variable(1, 0, "leg", "0"), variable(0, 0, "arrived", "false"), variable(1, 0, "arrived", "false"),
                variable(0, 3, "leg", "1"), variable(1, 3, "leg", "2"), variable(0, 4, "leg", "2"),
                variable(1, 4, "arrived", "true"), end(6));
        assertThat(report.names()).endsWith("variable:leg", "variable:arrived");
        // Both end with leg 2: met, and 0 (not -0) counts as holding.
        assertThat(report.value("variable:leg")).isEqualTo(0.0);
        assertThat(Double.doubleToRawLongBits(report.value("variable:leg"))).isZero();
        // Robot 0 ends with arrived false: 0 against the wanted 1.
        RobustnessValue arrived = report.find("variable:arrived").orElseThrow();
        assertThat(arrived.value()).isEqualTo(-1);
        assertThat(arrived.robot()).isZero();
        assertThat(arrived.tS()).isZero();
        assertThat(arrived.why()).isEqualTo("robot 0 ends with arrived = false (from 0.000 s), wanted 1.0");
        RobustnessReport missed = measure(new RobustnessGoal(null, Map.of("leg", 3.5)), variable(0, 0, "leg", "1"),
                end(2));
        assertThat(missed.value("variable:leg")).isEqualTo(-2.5);
    }

    @Test
    void aVariableTheTraceDoesNotRecordIsRefusedNamingWhatItRecords() throws Exception {
        Path file = write(HEADER, variable(0, 0, "leg", "0"), variable(0, 0, "loc", "\"init\""), end(2));
        assertThatThrownBy(() -> Robustness.measure(file, new RobustnessGoal(null, Map.of("lgs", 1.0)), 0.5))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("the trace records no variable 'lgs': it records leg, loc");
        assertThatThrownBy(() -> Robustness.measure(file, new RobustnessGoal(null, Map.of("loc", 1.0)), 0.5))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("variable 'loc' of robot 0 ends as \"init\", not a number: a wanted value is a number "
                        + "(a boolean counts as 1 or 0)");
        Path none = write(HEADER, pos(0, 0, 0), end(2));
        assertThatThrownBy(() -> Robustness.measure(none, new RobustnessGoal(null, Map.of("leg", 1.0)), 0.5))
                .hasMessageStartingWith("the trace records no variable 'leg': it records none");
    }

    @Test
    void aReportNamesItsValuesWhenAskedForAnother() throws Exception {
        RobustnessReport report = measure(pos(0, 0, 0), end(1));
        assertThatThrownBy(() -> report.value("goalSlack")).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("no robustness value 'goalSlack' in this report; it has D1, D2, F1, F2, A1, "
                        + "unsafeClearance, unsafeDwell, smallestGap");
        assertThat(report.find("goalSlack")).isEmpty();
        assertThatThrownBy(() -> new RobustnessGoal(Double.NaN, Map.of())).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Robustness.measure(write(HEADER, end(1)), RobustnessGoal.NONE, -1))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void theMinimumIsOverSegmentsAndRobots() throws Exception {
        // Two segments: the first comes within 10 mm before done, the second within 30 mm.
        RobustnessReport report = measure(pos(0, 990, 0), call(1, 1000, 0, "[]"), flags(1, true, false, false),
                flags(1.6, false, true, false), call(2, 3000, 0, "[]"), flags(2, true, false, false),
                pos(3, 2970, 0), flags(3.6, false, true, false), end(5));
        assertThat(report.value("D1")).isCloseTo(20.001, within(1e-9));
        assertThat(report.find("D1").orElseThrow().tS()).isEqualTo(3.6);
    }
}
