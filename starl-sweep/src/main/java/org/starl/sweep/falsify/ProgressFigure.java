package org.starl.sweep.falsify;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.geom.Ellipse2D;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.renderer.xy.XYStepRenderer;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.starl.sim.plot.RobotColours;

/**
 * {@code progress.png}: the objective against the runs so far, drawn off-screen with JFreeChart
 * as the sweep report's figures are: each run a point (at its run number), the best so far a
 * line, zero (below which a run is a counterexample) marked. A run of no finite objective (refused,
 * or vacuous: +Infinity) has no point; the title says how many.
 */
final class ProgressFigure {
    /** The file's name in the output directory. */
    static final String FILE = "progress.png";
    /** Width of the PNG, pixels. */
    static final int WIDTH = 1000;
    /** Height of the PNG, pixels. */
    static final int HEIGHT = 600;

    private ProgressFigure() {
    }

    static void write(Search search, List<FalsifyRun> runs, Path file) throws IOException {
        XYSeries points = new XYSeries("each run", false, true);
        XYSeries best = new XYSeries("best so far", false, true);
        double least = Double.POSITIVE_INFINITY;
        int undrawn = 0;
        for (FalsifyRun run : runs) {
            double objective = run.objective();
            if (!Double.isFinite(objective)) {
                undrawn++;
                continue;
            }
            points.add(run.run(), objective);
            if (objective < least) {
                least = objective;
            }
            best.add(run.run(), least);
        }
        if (!runs.isEmpty() && best.getItemCount() > 0) {
            // The line goes on to the last run, whether or not it was drawn.
            best.add(runs.get(runs.size() - 1).run(), least);
        }
        XYLineAndShapeRenderer dots = new XYLineAndShapeRenderer(false, true);
        dots.setSeriesShape(0, new Ellipse2D.Double(-3, -3, 6, 6));
        dots.setSeriesPaint(0, RobotColours.of(0));
        // The best so far holds until a run beats it: a step, not a slope between the runs that did.
        XYStepRenderer steps = new XYStepRenderer();
        steps.setSeriesStroke(0, new BasicStroke(2f));
        steps.setSeriesPaint(0, RobotColours.of(1));
        NumberAxis runAxis = new NumberAxis("run");
        runAxis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        runAxis.setAutoRangeIncludesZero(true);
        NumberAxis objectiveAxis = new NumberAxis("objective: min of " + String.join(", ", search.objective())
                + " (below 0: a counterexample)");
        objectiveAxis.setAutoRangeIncludesZero(true);
        XYPlot plot = new XYPlot(new XYSeriesCollection(points), runAxis, objectiveAxis, dots);
        plot.setDataset(1, new XYSeriesCollection(best));
        plot.setRenderer(1, steps);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        ValueMarker zero = new ValueMarker(0, Color.RED, new BasicStroke(1.5f, BasicStroke.CAP_BUTT,
                BasicStroke.JOIN_MITER, 10f, new float[] {6f, 4f}, 0f));
        zero.setLabel("0");
        zero.setLabelAnchor(org.jfree.chart.ui.RectangleAnchor.TOP_LEFT);
        zero.setLabelTextAnchor(TextAnchor.BOTTOM_LEFT);
        plot.addRangeMarker(zero);
        String title = "Objective against runs (" + search.method() + ", " + runs.size() + " runs"
                + (undrawn == 0 ? "" : ", " + undrawn + " without a finite objective not drawn") + ")";
        JFreeChart chart = new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        ChartUtils.saveChartAsPNG(file.toFile(), chart, WIDTH, HEIGHT);
    }
}
