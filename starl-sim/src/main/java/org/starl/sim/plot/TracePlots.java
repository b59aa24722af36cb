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
import org.jfree.chart.JFreeChart;
import org.jfree.chart.annotations.XYShapeAnnotation;
import org.jfree.chart.annotations.XYTextAnnotation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.plot.CombinedDomainXYPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.XYSeries;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.sim.trace.RecordedRun;

/**
 * The figures of a recorded run in space and time, drawn with JFreeChart (the paper's Figures
 * 3 and 4): the trajectories in the plane, x and y against time, and for a run with aircraft
 * their heights against time; {@link #writeAll} writes them with the flags ({@link FlagPlots}).
 * Axes are in millimetres and seconds; every series is named by robot and platform.
 */
public final class TracePlots {
    /** Width of every PNG, pixels. */
    public static final int WIDTH = 1000;
    /** Height of every PNG, pixels. */
    public static final int HEIGHT = 700;
    private static final Color OBSTACLE = new Color(120, 120, 120, 160);

    private TracePlots() {
    }

    /**
     * Writes {@code trajectories.png}, {@code positions.png} and {@code flags.png} into {@code dir},
     * and {@code heights.png} if a robot of the run is aerial; returns them.
     */
    public static List<Path> writeAll(RecordedRun run, Path dir) throws IOException {
        Files.createDirectories(dir);
        List<Path> files = new ArrayList<>();
        files.add(Charts.write(trajectories(run), dir.resolve("trajectories.png")));
        files.add(Charts.write(positions(run), dir.resolve("positions.png")));
        files.add(Charts.write(FlagPlots.flags(run), dir.resolve("flags.png")));
        if (run.robots().stream().anyMatch(RecordedRun.Robot::aerial)) {
            files.add(Charts.write(heights(run), dir.resolve("heights.png")));
        }
        return files;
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
            XYSeries path = new XYSeries(Charts.label(robot), false, true);
            robot.poses().forEach(p -> path.add(p.x(), p.y()));
            data.add(path);
            renderer.setSeriesPaint(s, Charts.colour(robot.id()));
            renderer.setSeriesStroke(s, new BasicStroke(1.5f));
            s++;
        }
        XYSeries waypoints = new XYSeries("way-points", false, true);
        run.waypoints().forEach(w -> waypoints.add(w.x(), w.y()));
        data.add(waypoints);
        Charts.showAsShapes(renderer, s++, Color.BLACK, diamond(6));
        for (RecordedRun.Robot robot : run.robots()) {
            XYSeries calls = new XYSeries(Charts.label(robot) + " doReachAvoid", false, true);
            for (RecordedRun.Call call : robot.calls()) {
                RecordedRun.Sample at = Charts.sampleAt(robot, call.t());
                if (at != null) {
                    calls.add(at.x(), at.y());
                    callPlaces.add(new double[] {robot.id(), call.t(), at.x(), at.y()});
                }
            }
            data.add(calls);
            Charts.showAsShapes(renderer, s++, Charts.colour(robot.id()), new Ellipse2D.Double(-4, -4, 8, 8));
        }
        // The plot is made once its data are complete: it would look at all of them again on every change.
        boolean world = run.worldMax().x() > run.worldMin().x() && run.worldMax().y() > run.worldMin().y();
        SeriesDataset dataset = new SeriesDataset(data);
        NumberAxis xAxis = world ? Charts.fixedAxis("x (mm)", run.worldMin().x(), run.worldMax().x(), 0)
                : Charts.fixedAxis("x (mm)", dataset, true);
        NumberAxis yAxis = world ? Charts.fixedAxis("y (mm)", run.worldMin().y(), run.worldMax().y(), 0)
                : Charts.fixedAxis("y (mm)", dataset, false);
        XYPlot plot = new XYPlot(dataset, xAxis, yAxis, renderer);
        for (XYTextAnnotation label : callLabels(callPlaces, xAxis, yAxis)) {
            plot.addAnnotation(label);
        }
        for (Obstacle obstacle : run.obstacles().items()) {
            plot.addAnnotation(new XYShapeAnnotation(outline(obstacle), new BasicStroke(1f), Color.DARK_GRAY, OBSTACLE));
        }
        return Charts.chart(run.scenario() + ": trajectories", plot, run.robots());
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
                label.setPaint(Charts.colour((int) place[0]).darker());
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
        CombinedDomainXYPlot plot = new CombinedDomainXYPlot(Charts.timeAxis(run));
        plot.add(coordinate(run, true));
        plot.add(coordinate(run, false));
        return Charts.chart(run.scenario() + ": x and y against time", plot, run.robots());
    }


    private static XYPlot coordinate(RecordedRun run, boolean x) {
        List<XYSeries> data = new ArrayList<>();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, false);
        String name = x ? "x" : "y";
        int s = 0;
        for (RecordedRun.Robot robot : run.robots()) {
            Color colour = Charts.colour(robot.id());
            XYSeries value = new XYSeries(Charts.label(robot) + " " + name, false, true);
            robot.poses().forEach(p -> value.add(p.t(), x ? p.x() : p.y()));
            data.add(value);
            renderer.setSeriesPaint(s, colour);
            s++;
            XYSeries target = new XYSeries(Charts.label(robot) + " target " + name, false, true);
            XYSeries calls = new XYSeries(Charts.label(robot) + " calls", false, true);
            for (RecordedRun.Call call : robot.calls()) {
                double v = x ? call.target().x() : call.target().y();
                if (!target.isEmpty()) {
                    // A step: the old target until this call.
                    target.add(call.t(), target.getY(target.getItemCount() - 1));
                }
                target.add(call.t(), v);
                RecordedRun.Sample at = Charts.sampleAt(robot, call.t());
                if (at != null) {
                    calls.add(call.t(), x ? at.x() : at.y());
                }
            }
            Charts.addTargets(data, renderer, s++, target, colour, run.endS());
            data.add(calls);
            Charts.showAsShapes(renderer, s, colour, new Ellipse2D.Double(-4, -4, 8, 8));
            renderer.setSeriesShapesFilled(s, false);
            renderer.setSeriesVisibleInLegend(s, false);
            s++;
        }
        SeriesDataset dataset = new SeriesDataset(data);
        return new XYPlot(dataset, null, Charts.fixedAxis(name + " (mm)", dataset, false), renderer);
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
            Color colour = Charts.colour(robot.id());
            XYSeries z = new XYSeries(Charts.label(robot) + " z", false, true);
            robot.poses().forEach(p -> z.add(p.t(), p.z()));
            data.add(z);
            renderer.setSeriesPaint(s, colour);
            renderer.setSeriesStroke(s, new BasicStroke(1.5f));
            s++;
            XYSeries target = new XYSeries(Charts.label(robot) + " target z", false, true);
            for (RecordedRun.Call call : robot.calls()) {
                if (!target.isEmpty()) {
                    target.add(call.t(), target.getY(target.getItemCount() - 1));
                }
                target.add(call.t(), call.target().z());
            }
            Charts.addTargets(data, renderer, s++, target, colour, run.endS());
        }
        SeriesDataset dataset = new SeriesDataset(data);
        double[] z = dataset.bounds(false);
        boolean world = run.worldMax().z() > run.worldMin().z();
        NumberAxis zAxis = world ? Charts.fixedAxis("z (mm)", Math.min(run.worldMin().z(), lowOr(z, 0)),
                Math.max(run.worldMax().z(), highOr(z, 0)), Charts.AUTO_MARGIN) : Charts.fixedAxis("z (mm)", dataset, false);
        XYPlot plot = new XYPlot(dataset, Charts.timeAxis(run), zAxis, renderer);
        return Charts.chart(run.scenario() + ": heights of the aircraft against time", plot, aircraft);
    }


    private static double lowOr(double[] bounds, double otherwise) {
        return Double.isNaN(bounds[0]) ? otherwise : bounds[0];
    }

    private static double highOr(double[] bounds, double otherwise) {
        return Double.isNaN(bounds[1]) ? otherwise : bounds[1];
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


    private static String seconds(double t) {
        return String.format(Locale.ROOT, "%.1f s", t);
    }
}
