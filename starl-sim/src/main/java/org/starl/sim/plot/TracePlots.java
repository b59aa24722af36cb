package org.starl.sim.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.LegendItemSource;
import org.jfree.chart.annotations.XYShapeAnnotation;
import org.jfree.chart.annotations.XYTextAnnotation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.SymbolAxis;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.renderer.xy.XYStepRenderer;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.XYSeries;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.sim.text.Counted;
import org.starl.sim.trace.RecordedRun;

/**
 * The figures of a recorded run, drawn with JFreeChart (the paper's Figures 3 and 4, and the
 * flags): the trajectories in the plane, x and y against time, the flags against time, and for
 * a run with aircraft their heights against time. Axes are in millimetres and seconds; every
 * series is named by robot and platform.
 */
public final class TracePlots {
    /** Width of every PNG, pixels. */
    public static final int WIDTH = 1000;
    /** Height of every PNG, pixels. */
    public static final int HEIGHT = 700;
    private static final Color OBSTACLE = new Color(120, 120, 120, 160);
    private static final float[] DASH = {6f, 4f};
    /** The margin JFreeChart's automatic range leaves on each side, as a fraction of the range. */
    private static final double AUTO_MARGIN = 0.05;
    /** The robots the legend names; it counts the others. */
    static final int LEGEND_ROBOTS = 8;
    /** The most robots with a flags panel each; with more, one panel counts them. */
    static final int FLAG_PANELS = 16;

    private TracePlots() {
    }

    /**
     * Writes {@code trajectories.png}, {@code positions.png} and {@code flags.png} into {@code dir},
     * and {@code heights.png} if a robot of the run is aerial; returns them.
     */
    public static List<Path> writeAll(RecordedRun run, Path dir) throws IOException {
        Files.createDirectories(dir);
        List<Path> files = new ArrayList<>();
        files.add(write(trajectories(run), dir.resolve("trajectories.png")));
        files.add(write(positions(run), dir.resolve("positions.png")));
        files.add(write(flags(run), dir.resolve("flags.png")));
        if (run.robots().stream().anyMatch(RecordedRun.Robot::aerial)) {
            files.add(write(heights(run), dir.resolve("heights.png")));
        }
        return files;
    }

    private static Path write(JFreeChart chart, Path file) throws IOException {
        ChartUtils.saveChartAsPNG(file.toFile(), chart, WIDTH, HEIGHT);
        return file;
    }

    /** The name of a robot's series: robot and platform. */
    static String label(RecordedRun.Robot robot) {
        return "robot " + robot.id() + " (" + robot.platform() + ")";
    }

    private static Color colour(int id) {
        // The viewer draws each robot in the same colour.
        return RobotColours.of(id);
    }

    /**
     * Trajectories in the plane: one series per robot, the way-points, and each robot's position
     * when a {@code doReachAvoid} call completed, labelled with its time where the label keeps
     * clear of the labels before it ({@link CallLabels}); obstacles drawn to scale.
     */
    public static JFreeChart trajectories(RecordedRun run) {
        List<XYSeries> data = new ArrayList<>();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, false);
        // Each call's robot, time and place, labelled once the axes' ranges are known.
        List<double[]> callPlaces = new ArrayList<>();
        int s = 0;
        for (RecordedRun.Robot robot : run.robots()) {
            XYSeries path = new XYSeries(label(robot), false, true);
            robot.poses().forEach(p -> path.add(p.x(), p.y()));
            data.add(path);
            renderer.setSeriesPaint(s, colour(robot.id()));
            renderer.setSeriesStroke(s, new BasicStroke(1.5f));
            s++;
        }
        XYSeries waypoints = new XYSeries("way-points", false, true);
        run.waypoints().forEach(w -> waypoints.add(w.x(), w.y()));
        data.add(waypoints);
        showAsShapes(renderer, s++, Color.BLACK, diamond(6));
        for (RecordedRun.Robot robot : run.robots()) {
            XYSeries calls = new XYSeries(label(robot) + " doReachAvoid", false, true);
            for (RecordedRun.Call call : robot.calls()) {
                RecordedRun.Sample at = sampleAt(robot, call.t());
                if (at != null) {
                    calls.add(at.x(), at.y());
                    callPlaces.add(new double[] {robot.id(), call.t(), at.x(), at.y()});
                }
            }
            data.add(calls);
            showAsShapes(renderer, s++, colour(robot.id()), new Ellipse2D.Double(-4, -4, 8, 8));
        }
        // The plot is made once its data are complete: it would look at all of them again on every change.
        boolean world = run.worldMax().x() > run.worldMin().x() && run.worldMax().y() > run.worldMin().y();
        SeriesDataset dataset = new SeriesDataset(data);
        NumberAxis xAxis = world ? fixedAxis("x (mm)", run.worldMin().x(), run.worldMax().x(), 0)
                : fixedAxis("x (mm)", dataset, true);
        NumberAxis yAxis = world ? fixedAxis("y (mm)", run.worldMin().y(), run.worldMax().y(), 0)
                : fixedAxis("y (mm)", dataset, false);
        XYPlot plot = new XYPlot(dataset, xAxis, yAxis, renderer);
        for (XYTextAnnotation label : callLabels(callPlaces, xAxis, yAxis)) {
            plot.addAnnotation(label);
        }
        for (Obstacle obstacle : run.obstacles().items()) {
            plot.addAnnotation(new XYShapeAnnotation(outline(obstacle), new BasicStroke(1f), Color.DARK_GRAY, OBSTACLE));
        }
        return chart(run.scenario() + ": trajectories", plot, run.robots());
    }

    /** The plot area of a figure, about: the PNG less its title, legend and axes, pixels. */
    static final double PLOT_WIDTH_PX = WIDTH - 110;
    static final double PLOT_HEIGHT_PX = HEIGHT - 170;

    /** The time labels of the calls at {@code places} ({robot, t, x, y}) that keep clear of each other. */
    static List<XYTextAnnotation> callLabels(List<double[]> places, NumberAxis x, NumberAxis y) {
        CallLabels space = new CallLabels(x.getLowerBound(), x.getUpperBound(), y.getLowerBound(), y.getUpperBound(),
                PLOT_WIDTH_PX, PLOT_HEIGHT_PX);
        List<XYTextAnnotation> labels = new ArrayList<>();
        Font font = new Font(Font.SANS_SERIF, Font.PLAIN, 10);
        for (double[] place : places) {
            String text = seconds(place[1]);
            if (space.place(place[2], place[3], text)) {
                XYTextAnnotation label = new XYTextAnnotation(text, place[2], place[3]);
                label.setFont(font);
                label.setTextAnchor(TextAnchor.BOTTOM_LEFT);
                label.setPaint(colour((int) place[0]).darker());
                labels.add(label);
            }
        }
        return labels;
    }

    /**
     * x and y against time: per robot its coordinate, the call times as circles on it and the
     * targets as dashed steps.
     */
    public static JFreeChart positions(RecordedRun run) {
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(timeAxis(run));
        plot.add(coordinate(run, true));
        plot.add(coordinate(run, false));
        return chart(run.scenario() + ": x and y against time", plot, run.robots());
    }

    private static XYPlot coordinate(RecordedRun run, boolean x) {
        List<XYSeries> data = new ArrayList<>();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, false);
        String name = x ? "x" : "y";
        int s = 0;
        for (RecordedRun.Robot robot : run.robots()) {
            Color colour = colour(robot.id());
            XYSeries value = new XYSeries(label(robot) + " " + name, false, true);
            robot.poses().forEach(p -> value.add(p.t(), x ? p.x() : p.y()));
            data.add(value);
            renderer.setSeriesPaint(s, colour);
            s++;
            XYSeries target = new XYSeries(label(robot) + " target " + name, false, true);
            XYSeries calls = new XYSeries(label(robot) + " calls", false, true);
            for (RecordedRun.Call call : robot.calls()) {
                double v = x ? call.target().x() : call.target().y();
                if (!target.isEmpty()) {
                    // A step: the old target until this call.
                    target.add(call.t(), target.getY(target.getItemCount() - 1));
                }
                target.add(call.t(), v);
                RecordedRun.Sample at = sampleAt(robot, call.t());
                if (at != null) {
                    calls.add(call.t(), x ? at.x() : at.y());
                }
            }
            addTargets(data, renderer, s++, target, colour, run.endS());
            data.add(calls);
            showAsShapes(renderer, s, colour, new Ellipse2D.Double(-4, -4, 8, 8));
            renderer.setSeriesShapesFilled(s, false);
            renderer.setSeriesVisibleInLegend(s, false);
            s++;
        }
        SeriesDataset dataset = new SeriesDataset(data);
        return new XYPlot(dataset, null, fixedAxis(name + " (mm)", dataset, false), renderer);
    }

    /**
     * Writes the figure of each recorded variable of {@code names} ({@link #variable}) into
     * {@code dir} as {@code var-NAME.png}; returns them.
     *
     * @throws IllegalArgumentException if a variable is not recorded or cannot be drawn (see {@link #variable})
     */
    public static List<Path> writeVariables(RecordedRun run, List<String> names, Path dir) throws IOException {
        List<JFreeChart> charts = new ArrayList<>();
        for (String name : names) {
            charts.add(variable(run, name));
        }
        Files.createDirectories(dir);
        List<Path> files = new ArrayList<>();
        for (int i = 0; i < names.size(); i++) {
            files.add(write(charts.get(i), dir.resolve("var-" + names.get(i) + ".png")));
        }
        return files;
    }

    /** The names of the variables the trace records, in the order they first appear. */
    public static List<String> recordedVariables(RecordedRun run) {
        Set<String> names = new java.util.LinkedHashSet<>();
        for (RecordedRun.Robot robot : run.robots()) {
            for (RecordedRun.VariableValue value : robot.variables()) {
                names.add(value.name());
            }
        }
        return List.copyOf(names);
    }

    /**
     * A recorded variable against time, a step per robot that records it: numbers on a number
     * axis, booleans as false and true, texts (an enum's values) on an axis of their values in the
     * order they first appear.
     *
     * @throws IllegalArgumentException if no robot records {@code name}, or it holds positions, lists or values of
     *                                  several kinds, which have no axis: the message says which
     */
    public static JFreeChart variable(RecordedRun run, String name) {
        boolean numbers = false;
        boolean booleans = false;
        List<String> words = new ArrayList<>();
        Map<String, Integer> wordIndex = new java.util.HashMap<>();
        List<RecordedRun.Robot> recording = new ArrayList<>();
        for (RecordedRun.Robot robot : run.robots()) {
            boolean records = false;
            for (RecordedRun.VariableValue value : robot.variables()) {
                if (!value.name().equals(name)) {
                    continue;
                }
                records = true;
                com.fasterxml.jackson.databind.JsonNode v = value.value();
                if (v.isNumber()) {
                    numbers = true;
                } else if (v.isBoolean()) {
                    booleans = true;
                } else if (v.isTextual()) {
                    if (wordIndex.putIfAbsent(v.asText(), words.size()) == null) {
                        words.add(v.asText());
                    }
                } else if (!v.isNull()) {
                    throw new IllegalArgumentException(name + " holds " + (v.isArray() ? "lists" : "positions")
                            + ", which have no axis to be drawn on against time; starl export writes its values to "
                            + "variables.csv");
                }
            }
            if (records) {
                recording.add(robot);
            }
        }
        if (recording.isEmpty()) {
            throw new IllegalArgumentException("the trace records no variable " + name);
        }
        if ((numbers ? 1 : 0) + (booleans ? 1 : 0) + (words.isEmpty() ? 0 : 1) > 1) {
            throw new IllegalArgumentException(name + " holds values of several kinds (numbers, booleans, texts), "
                    + "which share no axis");
        }
        List<XYSeries> data = new ArrayList<>();
        XYStepRenderer renderer = new XYStepRenderer();
        int s = 0;
        for (RecordedRun.Robot robot : recording) {
            XYSeries series = new XYSeries(label(robot) + " " + name, false, true);
            for (RecordedRun.VariableValue value : robot.variables()) {
                if (value.name().equals(name)) {
                    com.fasterxml.jackson.databind.JsonNode v = value.value();
                    // A Float that is not finite is written as null: a gap.
                    double y = v.isNumber() ? v.asDouble() : v.isBoolean() ? (v.asBoolean() ? 1 : 0)
                            : v.isTextual() ? wordIndex.get(v.asText()) : Double.NaN;
                    series.add(value.t(), Double.isNaN(y) ? null : y);
                }
            }
            if (!series.isEmpty()) {
                series.add(run.endS(), series.getY(series.getItemCount() - 1));
            }
            data.add(series);
            renderer.setSeriesPaint(s, colour(robot.id()));
            renderer.setSeriesStroke(s, new BasicStroke(1.5f));
            s++;
        }
        SeriesDataset dataset = new SeriesDataset(data);
        NumberAxis axis;
        if (booleans) {
            axis = new SymbolAxis(name, new String[] {"false", "true"});
            axis.setRange(-0.3, 1.3);
        } else if (!words.isEmpty()) {
            axis = new SymbolAxis(name, words.toArray(new String[0]));
            axis.setRange(-0.5, words.size() - 0.5);
        } else {
            axis = fixedAxis(name, dataset, false);
        }
        XYPlot plot = new XYPlot(dataset, timeAxis(run), axis, renderer);
        return chart(run.scenario() + ": " + name + " against time", plot, recording);
    }

    /**
     * The heights of the aerial robots against time: z per aircraft (a ground robot's is 0 and is
     * left out), its targets' heights as dashed steps.
     */
    public static JFreeChart heights(RecordedRun run) {
        List<XYSeries> data = new ArrayList<>();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, false);
        int s = 0;
        List<RecordedRun.Robot> aircraft = new ArrayList<>();
        for (RecordedRun.Robot robot : run.robots()) {
            if (!robot.aerial()) {
                continue;
            }
            aircraft.add(robot);
            Color colour = colour(robot.id());
            XYSeries z = new XYSeries(label(robot) + " z", false, true);
            robot.poses().forEach(p -> z.add(p.t(), p.z()));
            data.add(z);
            renderer.setSeriesPaint(s, colour);
            renderer.setSeriesStroke(s, new BasicStroke(1.5f));
            s++;
            XYSeries target = new XYSeries(label(robot) + " target z", false, true);
            for (RecordedRun.Call call : robot.calls()) {
                if (!target.isEmpty()) {
                    target.add(call.t(), target.getY(target.getItemCount() - 1));
                }
                target.add(call.t(), call.target().z());
            }
            addTargets(data, renderer, s++, target, colour, run.endS());
        }
        SeriesDataset dataset = new SeriesDataset(data);
        double[] z = dataset.bounds(false);
        boolean world = run.worldMax().z() > run.worldMin().z();
        NumberAxis zAxis = world ? fixedAxis("z (mm)", Math.min(run.worldMin().z(), lowOr(z, 0)),
                Math.max(run.worldMax().z(), highOr(z, 0)), AUTO_MARGIN) : fixedAxis("z (mm)", dataset, false);
        XYPlot plot = new XYPlot(dataset, timeAxis(run), zAxis, renderer);
        return chart(run.scenario() + ": heights of the aircraft against time", plot, aircraft);
    }

    private static double lowOr(double[] bounds, double otherwise) {
        return Double.isNaN(bounds[0]) ? otherwise : bounds[0];
    }

    private static double highOr(double[] bounds, double otherwise) {
        return Double.isNaN(bounds[1]) ? otherwise : bounds[1];
    }

    /**
     * The flags against time: per robot a panel with active, done and failed as steps; for a run of
     * more than {@value #FLAG_PANELS} robots, whose panels would be slivers, one panel of how many
     * robots are active, done and failed.
     */
    public static JFreeChart flags(RecordedRun run) {
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(timeAxis(run));
        String[] names = {"failed", "done", "active"};
        if (run.robots().size() > FLAG_PANELS) {
            plot.add(flagCounts(run, names));
            // Its legend names counts, not robots: nothing to leave out.
            return chart(run.scenario() + ": robots active, done and failed against time", plot, null);
        }
        List<XYPlot> panels = new ArrayList<>();
        for (RecordedRun.Robot robot : run.robots()) {
            List<XYSeries> data = new ArrayList<>();
            for (int f = 0; f < names.length; f++) {
                XYSeries series = new XYSeries(label(robot) + " " + names[f], false, true);
                series.add(0, f);
                for (RecordedRun.FlagChange change : robot.flags()) {
                    boolean on = f == 0 ? change.failed() : f == 1 ? change.done() : change.active();
                    series.add(change.t(), f + (on ? 0.8 : 0));
                }
                series.add(run.endS(), series.getY(series.getItemCount() - 1));
                data.add(series);
            }
            XYStepRenderer renderer = new XYStepRenderer();
            for (int f = 0; f < names.length; f++) {
                renderer.setSeriesPaint(f, FLAG_COLOURS[f]);
                renderer.setSeriesStroke(f, new BasicStroke(2f));
            }
            SymbolAxis levels = new SymbolAxis("robot " + robot.id(), names);
            levels.setRange(-0.3, 3.1);
            // The panel's label in the robot's colour, as its path on the other figures.
            levels.setLabelPaint(colour(robot.id()));
            panels.add(new XYPlot(new SeriesDataset(data), null, levels, renderer));
        }
        panels.forEach(plot::add);
        JFreeChart chart = chart(run.scenario() + ": flags against time", plot, null);
        // One item a flag: each flag has one colour in every panel.
        chart.getLegend().setSources(new LegendItemSource[] {() -> flagLegend(names)});
        return chart;
    }

    /** The colours of failed, done and active (the order of {@code names}). */
    private static final Color[] FLAG_COLOURS = {FlagColours.FAILED, FlagColours.DONE, FlagColours.ACTIVE};

    private static LegendItemCollection flagLegend(String[] names) {
        LegendItemCollection items = new LegendItemCollection();
        for (int f = names.length - 1; f >= 0; f--) {
            LegendItem item = new LegendItem(names[f], null, null, null, new Rectangle2D.Double(-6, -3, 12, 6),
                    FLAG_COLOURS[f]);
            items.add(item);
        }
        return items;
    }

    /** How many robots have each flag set, against time: every change of every robot, in time order. */
    private static XYPlot flagCounts(RecordedRun run, String[] names) {
        List<double[]> changes = new ArrayList<>();
        for (int r = 0; r < run.robots().size(); r++) {
            for (RecordedRun.FlagChange change : run.robots().get(r).flags()) {
                changes.add(new double[] {change.t(), r, change.failed() ? 1 : 0, change.done() ? 1 : 0,
                        change.active() ? 1 : 0});
            }
        }
        changes.sort(Comparator.comparingDouble(c -> c[0]));
        int[][] flags = new int[run.robots().size()][names.length];
        int[] counts = new int[names.length];
        XYSeries[] series = new XYSeries[names.length];
        for (int f = 0; f < names.length; f++) {
            series[f] = new XYSeries("robots " + names[f], false, true);
            series[f].add(0, 0);
        }
        for (double[] change : changes) {
            int robot = (int) change[1];
            for (int f = 0; f < names.length; f++) {
                counts[f] += (int) change[2 + f] - flags[robot][f];
                flags[robot][f] = (int) change[2 + f];
                series[f].add(change[0], counts[f]);
            }
        }
        List<XYSeries> data = new ArrayList<>();
        XYStepRenderer renderer = new XYStepRenderer();
        for (int f = 0; f < names.length; f++) {
            series[f].add(run.endS(), counts[f]);
            data.add(series[f]);
            renderer.setSeriesPaint(f, FLAG_COLOURS[f]);
            renderer.setSeriesStroke(f, new BasicStroke(2f));
        }
        double most = 0;
        for (XYSeries each : series) {
            most = Math.max(most, each.getMaxY());
        }
        return new XYPlot(new SeriesDataset(data), null, fixedAxis("robots", 0, Math.max(1, most), AUTO_MARGIN), renderer);
    }

    /**
     * A chart whose legend names the series of at most the first {@value #LEGEND_ROBOTS} of
     * {@code robots} (those it draws), then says how many more there are; all its series if
     * {@code robots} is null.
     */
    private static JFreeChart chart(String title, org.jfree.chart.plot.Plot plot, List<RecordedRun.Robot> robots) {
        JFreeChart chart = new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        chart.getLegend().setSources(new LegendItemSource[] {() -> cappedLegend(plot.getLegendItems(), robots)});
        return chart;
    }

    /** The items of the first robots and those of no robot (the way-points), and a last one counting the rest. */
    private static LegendItemCollection cappedLegend(LegendItemCollection items, List<RecordedRun.Robot> robots) {
        if (robots == null || robots.size() <= LEGEND_ROBOTS) {
            return items;
        }
        Set<String> shown = new HashSet<>();
        for (int r = 0; r < LEGEND_ROBOTS; r++) {
            shown.add(label(robots.get(r)));
        }
        LegendItemCollection capped = new LegendItemCollection();
        for (int i = 0; i < items.getItemCount(); i++) {
            LegendItem item = items.get(i);
            String label = item.getLabel();
            int robotEnd = label.startsWith("robot ") ? label.indexOf(')') : -1;
            if (robotEnd < 0 || shown.contains(label.substring(0, robotEnd + 1))) {
                capped.add(item);
            }
        }
        LegendItem more = new LegendItem("… and " + Counted.of(robots.size() - LEGEND_ROBOTS,
                "more robot"), null, null, null, new Rectangle2D.Double(), Color.WHITE);
        more.setShapeVisible(false);
        more.setLineVisible(false);
        capped.add(more);
        return capped;
    }

    /**
     * An axis over {@code [lo, hi]} widened by {@code margin} of its length on each side. Every
     * axis is given its range: JFreeChart's automatic range looks each series up by its key, for
     * every series, which a run of thousands of robots makes quadratic.
     */
    private static NumberAxis fixedAxis(String label, double lo, double hi, double margin) {
        NumberAxis axis = new NumberAxis(label);
        axis.setAutoRangeIncludesZero(false);
        double low = lo;
        double high = hi;
        if (!(high >= low)) {
            // No data at all.
            low = 0;
            high = 1;
        }
        double pad = high > low ? (high - low) * margin : Math.max(1, Math.abs(low) * AUTO_MARGIN);
        axis.setRange(low - pad, high + pad);
        return axis;
    }

    /** An axis over the x ({@code x} true) or y values of every series of {@code data}, with JFreeChart's margins. */
    private static NumberAxis fixedAxis(String label, SeriesDataset data, boolean x) {
        double[] bounds = data.bounds(x);
        return fixedAxis(label, bounds[0], bounds[1], AUTO_MARGIN);
    }

    /** Time from 0 to the end of the run. */
    private static NumberAxis timeAxis(RecordedRun run) {
        return fixedAxis("t (s)", 0, run.endS(), AUTO_MARGIN);
    }

    /** The targets of a robot's calls as series {@code series}: a dashed step held to the run's end, not in the legend. */
    private static void addTargets(List<XYSeries> data, XYLineAndShapeRenderer renderer, int series, XYSeries target,
                                   Color colour, double endS) {
        if (!target.isEmpty()) {
            target.add(endS, target.getY(target.getItemCount() - 1));
        }
        data.add(target);
        renderer.setSeriesPaint(series, colour);
        renderer.setSeriesStroke(series, new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, DASH, 0f));
        renderer.setSeriesVisibleInLegend(series, false);
    }

    private static void showAsShapes(XYLineAndShapeRenderer renderer, int series, Color colour, Shape shape) {
        renderer.setSeriesLinesVisible(series, false);
        renderer.setSeriesShapesVisible(series, true);
        renderer.setSeriesShape(series, shape);
        renderer.setSeriesPaint(series, colour);
    }

    private static Shape diamond(double r) {
        Path2D.Double d = new Path2D.Double();
        d.moveTo(0, -r);
        d.lineTo(r, 0);
        d.lineTo(0, r);
        d.lineTo(-r, 0);
        d.closePath();
        return d;
    }

    /** An obstacle's footprint in the plane, in millimetres; a ball or a column as its circle. */
    public static Shape outline(Obstacle obstacle) {
        if (obstacle instanceof BoxObstacle box) {
            return new Rectangle2D.Double(box.min().x(), box.min().y(), box.max().x() - box.min().x(),
                    box.max().y() - box.min().y());
        }
        if (obstacle instanceof RoundObstacle round) {
            double r = round.radiusMm();
            return new Ellipse2D.Double(round.center().x() - r, round.center().y() - r, 2 * r, 2 * r);
        }
        Path2D.Double path = new Path2D.Double();
        if (obstacle instanceof PrismObstacle prism) {
            List<PlanarPoint> corners = prism.corners();
            for (int i = 0; i < corners.size(); i++) {
                if (i == 0) {
                    path.moveTo(corners.get(i).x(), corners.get(i).y());
                } else {
                    path.lineTo(corners.get(i).x(), corners.get(i).y());
                }
            }
            path.closePath();
        }
        return path;
    }

    /** The robot's last pose at or before {@code t}, or its first. */
    static RecordedRun.Sample sampleAt(RecordedRun.Robot robot, double t) {
        List<RecordedRun.Sample> poses = robot.poses();
        if (poses.isEmpty()) {
            return null;
        }
        int lo = 0;
        int hi = poses.size() - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (poses.get(mid).t() <= t) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return poses.get(lo);
    }

    private static String seconds(double t) {
        return String.format(Locale.ROOT, "%.1f s", t);
    }
}
