package org.starl.sim.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.LegendItem;
import org.jfree.chart.LegendItemCollection;
import org.jfree.chart.LegendItemSource;
import org.jfree.chart.axis.SymbolAxis;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYStepRenderer;
import org.jfree.data.xy.XYSeries;
import org.starl.sim.trace.RecordedRun;

/**
 * The flags of a recorded run against time: active, done and failed as steps, a panel per
 * robot, or for a crowd one panel counting them.
 */
public final class FlagPlots {
    /** The most robots with a flags panel each; with more, one panel counts them. */
    static final int FLAG_PANELS = 16;

    private FlagPlots() {
    }

    /**
     * The flags against time: per robot a panel with active, done and failed as steps; for a run of
     * more than {@value #FLAG_PANELS} robots, whose panels would be slivers, one panel of how many
     * robots are active, done and failed.
     */
    public static JFreeChart flags(RecordedRun run) {
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(Charts.timeAxis(run));
        String[] names = {"failed", "done", "active"};
        if (run.robots().size() > FLAG_PANELS) {
            plot.add(flagCounts(run, names));
            // Its legend names counts, not robots: nothing to leave out.
            return Charts.chart(run.scenario() + ": robots active, done and failed against time", plot, null);
        }
        List<XYPlot> panels = new ArrayList<>();
        for (RecordedRun.Robot robot : run.robots()) {
            List<XYSeries> data = new ArrayList<>();
            for (int f = 0; f < names.length; f++) {
                XYSeries series = new XYSeries(Charts.label(robot) + " " + names[f], false, true);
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
            levels.setLabelPaint(Charts.colour(robot.id()));
            panels.add(new XYPlot(new SeriesDataset(data), null, levels, renderer));
        }
        panels.forEach(plot::add);
        JFreeChart chart = Charts.chart(run.scenario() + ": flags against time", plot, null);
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
        return new XYPlot(new SeriesDataset(data), null, Charts.fixedAxis("robots", 0, Math.max(1, most), Charts.AUTO_MARGIN), renderer);
    }

}
