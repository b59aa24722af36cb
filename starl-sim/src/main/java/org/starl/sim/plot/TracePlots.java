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
import java.util.List;
import java.util.Locale;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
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
import org.jfree.data.xy.XYSeriesCollection;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.sim.trace.RecordedRun;

/**
 * The figures of a recorded run, drawn with JFreeChart (the paper's Figures 3 and 4, and the
 * flags): the trajectories in the plane, x and y against time, the flags against time.
 * Axes are in millimetres and seconds; every series is named by robot and platform.
 */
public final class TracePlots {
    /** Width of every PNG, pixels. */
    public static final int WIDTH = 1000;
    /** Height of every PNG, pixels. */
    public static final int HEIGHT = 700;
    private static final Color OBSTACLE = new Color(120, 120, 120, 160);
    private static final float[] DASH = {6f, 4f};

    private TracePlots() {
    }

    /** Writes {@code trajectories.png}, {@code positions.png} and {@code flags.png} into {@code dir}; returns them. */
    public static List<Path> writeAll(RecordedRun run, Path dir) throws IOException {
        Files.createDirectories(dir);
        List<Path> files = new ArrayList<>();
        files.add(write(trajectories(run), dir.resolve("trajectories.png")));
        files.add(write(positions(run), dir.resolve("positions.png")));
        files.add(write(flags(run), dir.resolve("flags.png")));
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
     * when a {@code doReachAvoid} call completed, labelled with its time; obstacles drawn to scale.
     */
    public static JFreeChart trajectories(RecordedRun run) {
        XYSeriesCollection data = new XYSeriesCollection();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, false);
        XYPlot plot = new XYPlot(data, axis("x (mm)"), axis("y (mm)"), renderer);
        int s = 0;
        for (RecordedRun.Robot robot : run.robots()) {
            XYSeries path = new XYSeries(label(robot), false, true);
            robot.poses().forEach(p -> path.add(p.x(), p.y()));
            data.addSeries(path);
            renderer.setSeriesPaint(s, colour(robot.id()));
            renderer.setSeriesStroke(s, new BasicStroke(1.5f));
            s++;
        }
        XYSeries waypoints = new XYSeries("way-points", false, true);
        run.waypoints().forEach(w -> waypoints.add(w.x(), w.y()));
        data.addSeries(waypoints);
        showAsShapes(renderer, s++, Color.BLACK, diamond(6));
        for (RecordedRun.Robot robot : run.robots()) {
            XYSeries calls = new XYSeries(label(robot) + " doReachAvoid", false, true);
            for (RecordedRun.Call call : robot.calls()) {
                RecordedRun.Sample at = sampleAt(robot, call.t());
                if (at != null) {
                    calls.add(at.x(), at.y());
                    XYTextAnnotation text = new XYTextAnnotation(seconds(call.t()), at.x(), at.y());
                    text.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
                    text.setTextAnchor(TextAnchor.BOTTOM_LEFT);
                    text.setPaint(colour(robot.id()).darker());
                    plot.addAnnotation(text);
                }
            }
            data.addSeries(calls);
            showAsShapes(renderer, s++, colour(robot.id()), new Ellipse2D.Double(-4, -4, 8, 8));
        }
        for (Obstacle obstacle : run.obstacles().items()) {
            plot.addAnnotation(new XYShapeAnnotation(outline(obstacle), new BasicStroke(1f), Color.DARK_GRAY, OBSTACLE));
        }
        if (run.worldMax().x() > run.worldMin().x() && run.worldMax().y() > run.worldMin().y()) {
            plot.getDomainAxis().setRange(run.worldMin().x(), run.worldMax().x());
            plot.getRangeAxis().setRange(run.worldMin().y(), run.worldMax().y());
        }
        return chart(run.scenario() + ": trajectories", plot);
    }

    /**
     * x and y against time: per robot its coordinate, the call times as circles on it and the
     * targets as dashed steps.
     */
    public static JFreeChart positions(RecordedRun run) {
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(axis("t (s)"));
        plot.add(coordinate(run, true));
        plot.add(coordinate(run, false));
        return chart(run.scenario() + ": x and y against time", plot);
    }

    private static XYPlot coordinate(RecordedRun run, boolean x) {
        XYSeriesCollection data = new XYSeriesCollection();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, false);
        String name = x ? "x" : "y";
        int s = 0;
        for (RecordedRun.Robot robot : run.robots()) {
            Color colour = colour(robot.id());
            XYSeries value = new XYSeries(label(robot) + " " + name, false, true);
            robot.poses().forEach(p -> value.add(p.t(), x ? p.x() : p.y()));
            data.addSeries(value);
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
            if (!target.isEmpty()) {
                target.add(run.endS(), target.getY(target.getItemCount() - 1));
            }
            data.addSeries(target);
            renderer.setSeriesPaint(s, colour);
            renderer.setSeriesStroke(s, new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, DASH, 0f));
            renderer.setSeriesVisibleInLegend(s, false);
            s++;
            data.addSeries(calls);
            showAsShapes(renderer, s, colour, new Ellipse2D.Double(-4, -4, 8, 8));
            renderer.setSeriesShapesFilled(s, false);
            renderer.setSeriesVisibleInLegend(s, false);
            s++;
        }
        return new XYPlot(data, null, axis(name + " (mm)"), renderer);
    }

    /** The flags against time: per robot a panel with active, done and failed as steps. */
    public static JFreeChart flags(RecordedRun run) {
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(axis("t (s)"));
        for (RecordedRun.Robot robot : run.robots()) {
            XYSeriesCollection data = new XYSeriesCollection();
            String[] names = {"failed", "done", "active"};
            for (int f = 0; f < names.length; f++) {
                XYSeries series = new XYSeries(label(robot) + " " + names[f], false, true);
                series.add(0, f);
                for (RecordedRun.FlagChange change : robot.flags()) {
                    boolean on = f == 0 ? change.failed() : f == 1 ? change.done() : change.active();
                    series.add(change.t(), f + (on ? 0.8 : 0));
                }
                series.add(run.endS(), series.getY(series.getItemCount() - 1));
                data.addSeries(series);
            }
            XYStepRenderer renderer = new XYStepRenderer();
            Color colour = colour(robot.id());
            renderer.setSeriesPaint(0, colour.darker());
            renderer.setSeriesPaint(1, colour);
            renderer.setSeriesPaint(2, colour.brighter());
            SymbolAxis levels = new SymbolAxis("robot " + robot.id(), names);
            levels.setRange(-0.3, 3.1);
            plot.add(new XYPlot(data, null, levels, renderer));
        }
        return chart(run.scenario() + ": flags against time", plot);
    }

    private static JFreeChart chart(String title, org.jfree.chart.plot.Plot plot) {
        JFreeChart chart = new JFreeChart(title, JFreeChart.DEFAULT_TITLE_FONT, plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        return chart;
    }

    private static NumberAxis axis(String label) {
        NumberAxis axis = new NumberAxis(label);
        axis.setAutoRangeIncludesZero(false);
        return axis;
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
