package org.starl.sim.plot;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import javax.imageio.ImageIO;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.annotations.XYTextAnnotation;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.sim.trace.RecordedRun;
import org.starl.sim.view.Replays;

/** The figures and the replay's picture of a known two-robot trace: sizes, content and series. */
class TracePlotsTest {
    /** A Create that drives to (2000, 1000) and a quadrotor that flies to (500, 2500), with one call each. */
    static final String TRACE = """
            {"ev":"meta","format":"starl-trace/1","scenario":"known","seed":1,"robots":[{"id":0,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2},{"id":1,"platform":"ardrone2","qdMm":100,"dtS":1,"radiusMm":250,"dims":3}]}
            {"ev":"world","t":0,"min":[0,0,0],"max":[3000,3000,3000],"obstacles":[{"type":"box","min":[1200,1200,0],"max":[1600,1800,3000]},{"type":"polygon","points":[[2400,200],[2800,200],[2600,600]],"zmin":0,"zmax":3000}],"waypoints":[[2000,1000,0],[500,2500,1000]]}
            {"ev":"pos","t":0,"robot":0,"x":500,"y":500,"z":0,"yaw":0}
            {"ev":"pos","t":0,"robot":1,"x":500,"y":1500,"z":0,"yaw":0}
            {"ev":"reachavoid","t":0.5,"robot":0,"target":{"x":2000,"y":1000,"z":0},"unsafe":[]}
            {"ev":"flags","t":0.5,"robot":0,"active":true,"done":false,"failed":false}
            {"ev":"plan","t":0.52,"robot":0,"waypoints":[{"x":500,"y":500,"z":0},{"x":2000,"y":1000,"z":0}],"lengthMm":1581,"nodes":12}
            {"ev":"reachavoid","t":1,"robot":1,"target":{"x":500,"y":2500,"z":1000},"unsafe":[]}
            {"ev":"flags","t":1,"robot":1,"active":true,"done":false,"failed":false}
            {"ev":"pos","t":2,"robot":0,"x":1200,"y":700,"z":0,"yaw":0.3}
            {"ev":"pos","t":2,"robot":1,"x":500,"y":2000,"z":800,"yaw":0}
            {"ev":"pos","t":4,"robot":0,"x":2000,"y":1000,"z":0,"yaw":0.3}
            {"ev":"flags","t":4,"robot":0,"active":false,"done":true,"failed":false}
            {"ev":"shared","t":4,"robot":0,"name":"arrived","owner":0,"value":true}
            {"ev":"pos","t":5,"robot":1,"x":500,"y":2500,"z":1000,"yaw":0}
            {"ev":"flags","t":5,"robot":1,"active":false,"done":false,"failed":true}
            {"ev":"mystery","t":5,"robot":1}
            {"ev":"end","t":6,"reason":"until"}
            """;

    @TempDir
    static Path dir;
    static RecordedRun run;

    @BeforeAll
    static void read() throws Exception {
        Path trace = dir.resolve("known.jsonl");
        Files.writeString(trace, TRACE);
        run = RecordedRun.read(trace);
    }

    @Test
    void theReaderKeepsWhatTheFiguresDraw() {
        assertThat(run.scenario()).isEqualTo("known");
        assertThat(run.obstacles().items()).hasSize(2);
        assertThat(run.waypoints()).hasSize(2);
        assertThat(run.endS()).isEqualTo(6);
        assertThat(run.endReason()).isEqualTo("until");
        RecordedRun.Robot create = run.robots().get(0);
        assertThat(create.poses()).hasSize(3);
        assertThat(create.calls()).hasSize(1);
        assertThat(create.flags()).hasSize(2);
        assertThat(create.plans().get(0).waypoints()).hasSize(2);
        assertThat(create.shared().get(0).value()).isEqualTo("true");
        assertThat(run.robots().get(1).aerial()).isTrue();
    }

    @Test
    void aBallOrAColumnIsDrawnAsItsCircle() {
        java.awt.Shape ball = TracePlots.outline(RoundObstacle.ball(new ItemPosition(1000, 2000, 500), 300));
        assertThat(ball.getBounds2D()).isEqualTo(new java.awt.geom.Rectangle2D.Double(700, 1700, 600, 600));
        assertThat(ball.contains(1000 + 295, 2000)).isTrue();
        assertThat(ball.contains(1000 + 212, 2000 + 212)).as("on the diagonal, inside the circle").isTrue();
        assertThat(ball.contains(1000 + 250, 2000 + 250)).as("the square's corner is not the circle's").isFalse();
        java.awt.Shape column = TracePlots.outline(RoundObstacle.column(new ItemPosition(0, 0, 0), 100));
        assertThat(column.getBounds2D().getWidth()).isEqualTo(200);
    }

    @Test
    void trajectoriesHaveAPathPerRobotTheWayPointsAndTheCalls() {
        JFreeChart chart = TracePlots.trajectories(run);
        XYPlot plot = chart.getXYPlot();
        // Two paths, the way-points, and the calls of each robot.
        assertThat(plot.getDataset().getSeriesCount()).isEqualTo(5);
        assertThat(plot.getDataset().getSeriesKey(0)).isEqualTo("robot 0 (irobot-create)");
        assertThat(plot.getDataset().getSeriesKey(1)).isEqualTo("robot 1 (ardrone2)");
        assertThat(plot.getDataset().getItemCount(2)).isEqualTo(2);
        assertThat(plot.getDomainAxis().getLabel()).isEqualTo("x (mm)");
        // Two obstacles and one time label per call.
        assertThat(plot.getAnnotations()).hasSize(4);
    }

    @Test
    void positionsHaveXAndYPanelsWithTargetsAndCalls() {
        CombinedDomainXYPlot plot = (CombinedDomainXYPlot) TracePlots.positions(run).getPlot();
        List<XYPlot> panels = plot.getSubplots();
        assertThat(panels).hasSize(2);
        for (XYPlot panel : panels) {
            // Per robot: the coordinate, the target (dashed) and the calls (circles).
            assertThat(panel.getDataset().getSeriesCount()).isEqualTo(6);
            assertThat(panel.getDataset().getItemCount(5)).as("the quadrotor's call").isEqualTo(1);
            assertThat(panel.getDataset().getItemCount(4)).as("its target, held to the end").isEqualTo(2);
        }
        assertThat(plot.getDomainAxis().getLabel()).isEqualTo("t (s)");
        assertThat(panels.get(0).getRangeAxis().getLabel()).isEqualTo("x (mm)");
    }

    @Test
    void flagsHaveAPanelPerRobot() {
        CombinedDomainXYPlot plot = (CombinedDomainXYPlot) FlagPlots.flags(run).getPlot();
        assertThat(plot.getSubplots()).hasSize(2);
        XYPlot create = (XYPlot) plot.getSubplots().get(0);
        assertThat(create.getDataset().getSeriesCount()).isEqualTo(3);
    }

    @Test
    void thePngsAreWrittenAndNotBlank() throws Exception {
        List<Path> files = TracePlots.writeAll(run, dir.resolve("plots"));
        assertThat(files).extracting(f -> f.getFileName().toString())
                .containsExactly("trajectories.png", "positions.png", "flags.png", "heights.png");
        for (Path file : files) {
            BufferedImage image = ImageIO.read(file.toFile());
            assertThat(image.getWidth()).isEqualTo(TracePlots.WIDTH);
            assertThat(image.getHeight()).isEqualTo(TracePlots.HEIGHT);
            assertThat(distinctColours(image)).as(file + " is not blank").isGreaterThan(20);
        }
        BufferedImage trajectories = ImageIO.read(files.get(0).toFile());
        assertThat(contains(trajectories, RobotColours.of(0))).isTrue();
        assertThat(contains(trajectories, RobotColours.of(1))).isTrue();
    }

    @Test
    void heightsShowTheAircraftAloneWithTheHeightsOfTheirTargets() throws Exception {
        XYPlot plot = TracePlots.heights(run).getXYPlot();
        // The quadrotor's z and its target's z; the Create has no height to show.
        assertThat(plot.getDataset().getSeriesCount()).isEqualTo(2);
        assertThat(plot.getDataset().getSeriesKey(0)).isEqualTo("robot 1 (ardrone2) z");
        assertThat(plot.getDataset().getY(0, 2).doubleValue()).isEqualTo(1000);
        assertThat(plot.getDataset().getY(1, 0).doubleValue()).as("the target's height").isEqualTo(1000);
        assertThat(plot.getRangeAxis().getLabel()).isEqualTo("z (mm)");
        assertThat(plot.getDomainAxis().getLabel()).isEqualTo("t (s)");

        Path ground = dir.resolve("ground.jsonl");
        Files.writeString(ground, TRACE.lines().filter(line -> !line.contains("\"robot\":1"))
                .map(line -> line.replace(",{\"id\":1,\"platform\":\"ardrone2\",\"qdMm\":100,\"dtS\":1,"
                        + "\"radiusMm\":250,\"dims\":3}", ""))
                .reduce("", (a, b) -> a + b + "\n"));
        assertThat(TracePlots.writeAll(RecordedRun.read(ground), dir.resolve("ground")))
                .extracting(f -> f.getFileName().toString()).doesNotContain("heights.png").hasSize(3);
    }

    @Test
    void theFlagsAreThreeColoursFarApartTheSameInEveryPanelAndTheLegendNamesEachOnce() {
        JFreeChart chart = FlagPlots.flags(run);
        CombinedDomainXYPlot plot = (CombinedDomainXYPlot) chart.getPlot();
        List<Color> first = flagPaints((XYPlot) plot.getSubplots().get(0));
        assertThat(flagPaints((XYPlot) plot.getSubplots().get(1))).isEqualTo(first);
        for (int a = 0; a < 3; a++) {
            for (int b = a + 1; b < 3; b++) {
                assertThat(Cie76.distance(first.get(a), first.get(b))).as("flags %d and %d", a, b).isGreaterThan(50);
            }
        }
        assertThat(first).containsExactly(FlagColours.FAILED, FlagColours.DONE, FlagColours.ACTIVE);
        LegendItemCollection legend = chart.getLegend().getSources()[0].getLegendItems();
        assertThat(legend.getItemCount()).isEqualTo(3);
        assertThat(legend.get(0).getLabel()).isEqualTo("active");
    }

    private static List<Color> flagPaints(XYPlot panel) {
        return List.of((Color) panel.getRenderer().getSeriesPaint(0), (Color) panel.getRenderer().getSeriesPaint(1),
                (Color) panel.getRenderer().getSeriesPaint(2));
    }

    @Test
    void theRobotColoursArePairwiseFarApartForTenAndNeighboursDifferBeyond() {
        for (int a = 0; a < 10; a++) {
            assertThat(Cie76.distance(RobotColours.of(a), Color.WHITE)).as("robot %d against white", a)
                    .isGreaterThan(30);
            for (int b = a + 1; b < 10; b++) {
                assertThat(Cie76.distance(RobotColours.of(a), RobotColours.of(b))).as("robots %d and %d", a, b)
                        .isGreaterThan(25);
            }
        }
        for (int id = 9; id < 2000; id++) {
            assertThat(Cie76.distance(RobotColours.of(id), RobotColours.of(id + 1))).as("robots %d and %d", id, id + 1)
                    .isGreaterThan(40);
            assertThat(Cie76.distance(RobotColours.of(id + 1), Color.WHITE)).as("robot %d against white", id + 1)
                    .isGreaterThan(30);
        }
    }

    @Test
    void callLabelsThatWouldOverlapAreLeftOutAndTheirMarkersKept() throws Exception {
        // A robot that calls every 0.1 s while it creeps 3 m along x: 300 calls, 1 cm apart.
        StringBuilder trace = new StringBuilder(TRACE.lines().limit(2).reduce("", (a, b) -> a + b + "\n"));
        for (int k = 0; k < 300; k++) {
            double t = k / 10.0;
            trace.append("{\"ev\":\"pos\",\"t\":").append(t).append(",\"robot\":0,\"x\":").append(10 * k)
                    .append(",\"y\":500,\"z\":0,\"yaw\":0}\n");
            trace.append("{\"ev\":\"reachavoid\",\"t\":").append(t)
                    .append(",\"robot\":0,\"target\":{\"x\":3000,\"y\":500,\"z\":0},\"unsafe\":[]}\n");
        }
        trace.append("{\"ev\":\"end\",\"t\":30,\"reason\":\"until\"}\n");
        Path file = dir.resolve("chatty.jsonl");
        Files.writeString(file, trace);
        XYPlot plot = TracePlots.trajectories(RecordedRun.read(file)).getXYPlot();
        List<XYTextAnnotation> labels = plot.getAnnotations().stream().filter(XYTextAnnotation.class::isInstance)
                .map(XYTextAnnotation.class::cast).toList();
        assertThat(plot.getDataset().getItemCount(plot.getDataset().getSeriesCount() - 2)).as("every call's marker")
                .isEqualTo(300);
        // 3 m of the 3 m world are about 890 px: labels of 5 characters about 36 px wide, with their gaps 42 px.
        assertThat(labels).hasSizeBetween(15, 25);
        double pxPerMm = TracePlots.PLOT_WIDTH_PX / 3000;
        for (int i = 1; i < labels.size(); i++) {
            double apartPx = (labels.get(i).getX() - labels.get(i - 1).getX()) * pxPerMm;
            double widthPx = labels.get(i - 1).getText().length() * CallLabels.CHAR_PX;
            assertThat(apartPx).as("labels %d and %d", i - 1, i).isGreaterThan(widthPx);
        }
        assertThat(labels.get(0).getText()).isEqualTo("0.0 s");
        // The known run's two calls, far apart, keep both their labels.
        assertThat(TracePlots.trajectories(run).getXYPlot().getAnnotations().stream()
                .filter(XYTextAnnotation.class::isInstance)).hasSize(2);
    }

    @Test
    void labellingManyCallsTakesTimeInProportionToTheirNumber() {
        CallLabels labels = new CallLabels(0, 100_000, 0, 100_000, TracePlots.PLOT_WIDTH_PX, TracePlots.PLOT_HEIGHT_PX);
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            for (int k = 0; k < 200_000; k++) {
                // A tight spiral: most labels fall on others.
                double angle = k * 0.01;
                labels.place(50_000 + angle * 20 * Math.cos(angle), 50_000 + angle * 20 * Math.sin(angle), "12.3 s");
            }
        });
        assertThat(labels.placed()).isBetween(10, 5_000);
    }

    @Test
    void aRecordedVariableIsDrawnAgainstTimeOnAnAxisOfItsKind() throws Exception {
        Path file = dir.resolve("vars.jsonl");
        Files.writeString(file, """
                {"ev":"meta","format":"starl-trace/1","scenario":"vars","seed":1,"robots":[{"id":0,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2},{"id":1,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2}]}
                {"ev":"var","t":0,"robot":0,"name":"loc","value":"init"}
                {"ev":"var","t":0,"robot":0,"name":"leg","value":0}
                {"ev":"var","t":0,"robot":1,"name":"loc","value":"init"}
                {"ev":"var","t":1,"robot":0,"name":"loc","value":"go"}
                {"ev":"var","t":2,"robot":0,"name":"leg","value":1}
                {"ev":"var","t":2,"robot":0,"name":"goal","value":{"x":1000,"y":500,"z":0}}
                {"ev":"var","t":2.5,"robot":1,"name":"busy","value":true}
                {"ev":"end","t":3,"reason":"until"}
                """);
        RecordedRun vars = RecordedRun.read(file);
        assertThat(VariablePlots.recordedVariables(vars)).containsExactly("loc", "leg", "goal", "busy");

        XYPlot loc = VariablePlots.variable(vars, "loc").getXYPlot();
        assertThat(loc.getDataset().getSeriesCount()).as("both robots record loc").isEqualTo(2);
        assertThat(((org.jfree.chart.axis.SymbolAxis) loc.getRangeAxis()).getSymbols()).containsExactly("init", "go");
        // Robot 0: init from 0, go from 1 s, held to the end.
        assertThat(loc.getDataset().getY(0, 1).intValue()).isEqualTo(1);
        assertThat(loc.getDataset().getX(0, 2).doubleValue()).isEqualTo(3);

        XYPlot leg = VariablePlots.variable(vars, "leg").getXYPlot();
        assertThat(leg.getDataset().getSeriesCount()).isEqualTo(1);
        assertThat(leg.getRangeAxis().getLabel()).isEqualTo("leg");
        assertThat(leg.getDataset().getY(0, 1).doubleValue()).isEqualTo(1);

        XYPlot busy = VariablePlots.variable(vars, "busy").getXYPlot();
        assertThat(((org.jfree.chart.axis.SymbolAxis) busy.getRangeAxis()).getSymbols()).containsExactly("false", "true");

        assertThat(org.assertj.core.api.Assertions.catchThrowable(() -> VariablePlots.variable(vars, "goal")))
                .hasMessageStartingWith("goal holds positions, which have no axis");
        assertThat(org.assertj.core.api.Assertions.catchThrowable(() -> VariablePlots.variable(vars, "nothing")))
                .hasMessage("the trace records no variable nothing");
        assertThat(VariablePlots.writeVariables(vars, List.of("loc", "busy"), dir.resolve("var-plots")))
                .extracting(f -> f.getFileName().toString()).containsExactly("var-loc.png", "var-busy.png");
    }

    @Test
    void theReplaysPictureShowsTheRobotsWhereTheyWere() {
        BufferedImage image = Replays.render(run, 2, 600, 600);
        assertThat(distinctColours(image)).isGreaterThan(20);
        assertThat(contains(image, RobotColours.of(0))).isTrue();
        assertThat(contains(image, RobotColours.of(1))).isTrue();
    }

    @Test
    void twoThousandRobotsArePlottedAndReplayedQuicklyWithALegendOfTheFirstFew() throws Exception {
        StringBuilder trace = new StringBuilder("{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"crowd\","
                + "\"seed\":1,\"robots\":[");
        for (int id = 0; id < 2000; id++) {
            trace.append(id == 0 ? "" : ",").append("{\"id\":").append(id)
                    .append(",\"platform\":\"irobot-create\",\"qdMm\":50,\"dtS\":1,\"radiusMm\":165,\"dims\":2}");
        }
        trace.append("]}\n{\"ev\":\"world\",\"t\":0,\"min\":[0,0,0],\"max\":[100000,100000,3000],\"obstacles\":[],"
                + "\"waypoints\":[]}\n");
        for (int t = 0; t < 3; t++) {
            for (int id = 0; id < 2000; id++) {
                trace.append("{\"ev\":\"pos\",\"t\":").append(t).append(",\"robot\":").append(id).append(",\"x\":")
                        .append(id % 45 * 2000 + 500 + 100 * t).append(",\"y\":").append(id / 45 * 2000 + 500)
                        .append(",\"z\":0,\"yaw\":0}\n");
            }
        }
        for (int id = 0; id < 2000; id += 4) {
            trace.append("{\"ev\":\"reachavoid\",\"t\":1,\"robot\":").append(id)
                    .append(",\"target\":{\"x\":0,\"y\":0,\"z\":0},\"unsafe\":[]}\n")
                    .append("{\"ev\":\"flags\",\"t\":1,\"robot\":").append(id)
                    .append(",\"active\":true,\"done\":false,\"failed\":false}\n");
        }
        trace.append("{\"ev\":\"end\",\"t\":3,\"reason\":\"until\"}\n");
        Path file = dir.resolve("crowd.jsonl");
        Files.writeString(file, trace);
        assertTimeoutPreemptively(Duration.ofSeconds(30), () -> {
            RecordedRun crowd = RecordedRun.read(file);
            assertThat(TracePlots.writeAll(crowd, dir.resolve("crowd"))).hasSize(3);
            assertThat(distinctColours(Replays.render(crowd, 2, 600, 600))).isGreaterThan(20);
            JFreeChart trajectories = TracePlots.trajectories(crowd);
            LegendItemCollection legend = trajectories.getLegend().getSources()[0].getLegendItems();
            // The first 8 robots' paths and calls, the way-points, and the count of the others.
            assertThat(legend.getItemCount()).isEqualTo(2 * Charts.LEGEND_ROBOTS + 2);
            assertThat(legend.get(legend.getItemCount() - 1).getLabel()).isEqualTo("… and 1,992 more robots");
            CombinedDomainXYPlot flags = (CombinedDomainXYPlot) FlagPlots.flags(crowd).getPlot();
            XYPlot counts = (XYPlot) flags.getSubplots().get(0);
            assertThat(flags.getSubplots()).hasSize(1);
            assertThat(counts.getDataset().getSeriesKey(2)).isEqualTo("robots active");
            int last = counts.getDataset().getItemCount(2) - 1;
            assertThat(counts.getDataset().getX(2, last).doubleValue()).isEqualTo(3);
            assertThat(counts.getDataset().getY(2, last).intValue()).as("active from 1 s to the end").isEqualTo(500);
        });
    }

    static int distinctColours(BufferedImage image) {
        Set<Integer> colours = new HashSet<>();
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                colours.add(image.getRGB(x, y) & 0xffffff);
            }
        }
        return colours.size();
    }

    static boolean contains(BufferedImage image, Color colour) {
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if ((image.getRGB(x, y) & 0xffffff) == (colour.getRGB() & 0xffffff)) {
                    return true;
                }
            }
        }
        return false;
    }
}
