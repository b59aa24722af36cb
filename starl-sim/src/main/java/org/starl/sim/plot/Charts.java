package org.starl.sim.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Shape;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.LegendItemSource;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.starl.sim.text.Counted;
import org.starl.sim.trace.RecordedRun;

/**
 * What the figures of a recorded run share: the chart with its capped legend, axes given
 * their ranges, series labelled and coloured by robot, targets as dashed steps, and the
 * robot's pose at a time.
 */
final class Charts {
    /** The margin JFreeChart's automatic range leaves on each side, as a fraction of the range. */
    static final double AUTO_MARGIN = 0.05;
    /** The robots the legend names; it counts the others. */
    static final int LEGEND_ROBOTS = 8;
    private static final float[] DASH = {6f, 4f};

    private Charts() {
    }

    static Path write(JFreeChart chart, Path file) throws IOException {
        ChartUtils.saveChartAsPNG(file.toFile(), chart, TracePlots.WIDTH, TracePlots.HEIGHT);
        return file;
    }


    /** The name of a robot's series: robot and platform. */
    static String label(RecordedRun.Robot robot) {
        return "robot " + robot.id() + " (" + robot.platform() + ")";
    }


    static Color colour(int id) {
        // The viewer draws each robot in the same colour.
        return RobotColours.of(id);
    }


    /**
     * A chart whose legend names the series of at most the first {@value #LEGEND_ROBOTS} of
     * {@code robots} (those it draws), then says how many more there are; all its series if
     * {@code robots} is null.
     */
    static JFreeChart chart(String title, org.jfree.chart.plot.Plot plot, List<RecordedRun.Robot> robots) {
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
    static NumberAxis fixedAxis(String label, double lo, double hi, double margin) {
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
    static NumberAxis fixedAxis(String label, SeriesDataset data, boolean x) {
        double[] bounds = data.bounds(x);
        return fixedAxis(label, bounds[0], bounds[1], AUTO_MARGIN);
    }


    /** Time from 0 to the end of the run. */
    static NumberAxis timeAxis(RecordedRun run) {
        return fixedAxis("t (s)", 0, run.endS(), AUTO_MARGIN);
    }


    /** The targets of a robot's calls as series {@code series}: a dashed step held to the run's end, not in the legend. */
    static void addTargets(List<XYSeries> data, XYLineAndShapeRenderer renderer, int series, XYSeries target,
                                   Color colour, double endS) {
        if (!target.isEmpty()) {
            target.add(endS, target.getY(target.getItemCount() - 1));
        }
        data.add(target);
        renderer.setSeriesPaint(series, colour);
        renderer.setSeriesStroke(series, new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, DASH, 0f));
        renderer.setSeriesVisibleInLegend(series, false);
    }


    static void showAsShapes(XYLineAndShapeRenderer renderer, int series, Color colour, Shape shape) {
        renderer.setSeriesLinesVisible(series, false);
        renderer.setSeriesShapesVisible(series, true);
        renderer.setSeriesShape(series, shape);
        renderer.setSeriesPaint(series, colour);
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

}
