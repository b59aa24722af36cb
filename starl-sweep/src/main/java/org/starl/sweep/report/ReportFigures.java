package org.starl.sweep.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Paint;
import java.awt.geom.Ellipse2D;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.CategoryAxis;
import org.jfree.chart.axis.CategoryLabelPositions;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.SymbolAxis;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.plot.CategoryPlot;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.category.BoxAndWhiskerRenderer;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.statistics.BoxAndWhiskerItem;
import org.jfree.data.statistics.DefaultBoxAndWhiskerCategoryDataset;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;
import org.starl.sim.plot.RobotColours;
import org.starl.sweep.Column;

/**
 * The report's figures, drawn off-screen with JFreeChart: the times to finish by app and team
 * (a box plot), and for each parameter column the goal rate against its values with the Wilson
 * intervals as error bars, one series per app and team. An app and team has the same colour in
 * every figure: that of its place among all of them in {@link GroupKey#ORDER}.
 */
final class ReportFigures {
    /** Width of every PNG, pixels. */
    static final int WIDTH = 1000;
    /** Height of every PNG, pixels. */
    static final int HEIGHT = 600;
    /** The file of the times to finish. */
    static final String TIME_TO_FINISH = "time-to-finish.png";
    /** How far apart, in all, the series of a text parameter stand around each value, in places. */
    private static final double TEXT_SPREAD = 0.4;
    /** How far apart, in all, the series of a number parameter stand around each value, as a fraction of its range. */
    private static final double NUMBER_SPREAD = 0.02;
    /** How far a whisker reaches beyond the box, in box lengths (Tukey's fences). */
    private static final double WHISKER = 1.5;

    private ReportFigures() {
    }

    /** The file of the goal rate against {@code parameter}. */
    static String goalRateFile(Column parameter) {
        return "goal-rate-" + parameter.name() + ".png";
    }

    /** The colour of each app and team: a series' colour in every figure. */
    static Map<GroupKey, Color> colours(List<GroupSummary> byAppAndTeam) {
        Map<GroupKey, Color> colours = new TreeMap<>(GroupKey.ORDER);
        for (GroupSummary group : byAppAndTeam) {
            colours.put(group.key().withoutValue(), RobotColours.of(colours.size()));
        }
        return colours;
    }

    /**
     * Writes the box plot of the times to finish, a box per app and team with a finished run,
     * into {@code file}; false (and no file) if no run finished.
     */
    static boolean writeTimeToFinish(List<GroupSummary> byAppAndTeam, Map<GroupKey, Color> colours, Path file)
            throws IOException {
        DefaultBoxAndWhiskerCategoryDataset dataset = new DefaultBoxAndWhiskerCategoryDataset();
        List<Paint> paints = new ArrayList<>();
        for (GroupSummary group : byAppAndTeam) {
            FinishTimes times = group.times();
            if (times.count() == 0) {
                continue;
            }
            dataset.add(box(times), "all_done_s", group.key().appAndTeam() + " (n=" + times.count() + ")");
            paints.add(colours.get(group.key().withoutValue()));
        }
        if (paints.isEmpty()) {
            return false;
        }
        BoxAndWhiskerRenderer renderer = new BoxAndWhiskerRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public Paint getItemPaint(int row, int column) {
                return paints.get(column);
            }
        };
        renderer.setMeanVisible(false);
        renderer.setFillBox(true);
        renderer.setMaximumBarWidth(0.12);
        renderer.setDefaultOutlinePaint(Color.DARK_GRAY);
        renderer.setUseOutlinePaintForWhiskers(true);
        CategoryAxis groups = new CategoryAxis("app · team (runs that reached allDone)");
        groups.setMaximumCategoryLabelLines(3);
        if (paints.size() > 6) {
            groups.setCategoryLabelPositions(CategoryLabelPositions.UP_45);
        }
        NumberAxis seconds = new NumberAxis("time to finish, all_done_s (s)");
        seconds.setAutoRangeIncludesZero(true);
        CategoryPlot plot = new CategoryPlot(dataset, groups, seconds, renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart("Time to finish", JFreeChart.DEFAULT_TITLE_FONT, plot, false);
        chart.setBackgroundPaint(Color.WHITE);
        ChartUtils.saveChartAsPNG(file.toFile(), chart, WIDTH, HEIGHT);
        return true;
    }

    /** A box of the box plot: percentiles as the report's tables compute them, whiskers at Tukey's fences. */
    private static BoxAndWhiskerItem box(FinishTimes times) {
        double[] sorted = times.sortedS();
        double q1 = times.percentileS(25);
        double q3 = times.percentileS(75);
        double low = q1 - WHISKER * (q3 - q1);
        double high = q3 + WHISKER * (q3 - q1);
        double minRegular = Double.NaN;
        double maxRegular = Double.NaN;
        double sum = 0;
        List<Double> outliers = new ArrayList<>();
        for (double t : sorted) {
            sum += t;
            if (t < low || t > high) {
                outliers.add(t);
            } else {
                minRegular = Double.isNaN(minRegular) ? t : minRegular;
                maxRegular = t;
            }
        }
        // Every time beyond the whiskers is drawn as a dot: none is "far out".
        return new BoxAndWhiskerItem(sum / sorted.length, times.medianS(), q1, q3, minRegular, maxRegular,
                sorted[0], sorted[sorted.length - 1], outliers);
    }

    /**
     * Writes the goal rate against {@code parameter} into {@code file}: a point per app, team and
     * value with its interval as an error bar; a number parameter on a number axis, its points
     * joined, a text one with a place per value. False (and no file) if there is nothing to draw:
     * a number parameter without a value.
     */
    static boolean writeGoalRate(Column parameter, List<GroupSummary> byValue, Map<GroupKey, Color> colours,
            Path file) throws IOException {
        boolean numeric = ReportRun.numeric(parameter);
        List<GroupSummary> drawn = byValue.stream().filter(g -> !numeric || g.key().value() != null).toList();
        if (drawn.isEmpty()) {
            return false;
        }
        // The values in the tables' order (a text parameter's runs without one at "null", last).
        List<Object> values = drawn.stream().map(g -> g.key().value()).distinct()
                .sorted((a, b) -> GroupKey.ORDER.compare(new GroupKey("", "", a), new GroupKey("", "", b))).toList();
        Map<GroupKey, YIntervalSeries> series = new TreeMap<>(GroupKey.ORDER);
        for (GroupSummary group : drawn) {
            series.computeIfAbsent(group.key().withoutValue(), k -> new YIntervalSeries(k.appAndTeam(), false, true));
        }
        List<GroupKey> keys = new ArrayList<>(series.keySet());
        // The series stand a little apart at each value, so that one's error bar does not hide another's.
        double spread = TEXT_SPREAD;
        if (numeric) {
            double low = values.stream().mapToDouble(v -> (Double) v).min().orElseThrow();
            double high = values.stream().mapToDouble(v -> (Double) v).max().orElseThrow();
            spread = NUMBER_SPREAD * (high - low);
        }
        for (GroupSummary group : drawn) {
            GroupKey key = group.key().withoutValue();
            Object value = group.key().value();
            double x = (numeric ? (Double) value : values.indexOf(value)) + spread * offset(keys.indexOf(key), keys.size());
            GoalRate goal = group.goal();
            series.get(key).add(x, goal.rate(), goal.lower(), goal.upper());
        }
        YIntervalSeriesCollection dataset = new YIntervalSeriesCollection();
        XYErrorRenderer renderer = new XYErrorRenderer();
        renderer.setDrawXError(false);
        renderer.setDrawYError(true);
        renderer.setCapLength(8);
        renderer.setDefaultLinesVisible(numeric);
        for (GroupKey key : keys) {
            int s = dataset.getSeriesCount();
            dataset.addSeries(series.get(key));
            renderer.setSeriesPaint(s, colours.get(key));
            renderer.setSeriesStroke(s, new BasicStroke(1.5f));
            renderer.setSeriesShape(s, new Ellipse2D.Double(-4, -4, 8, 8));
        }
        ValueAxis xAxis;
        if (numeric) {
            NumberAxis number = new NumberAxis(parameter.name());
            number.setAutoRangeIncludesZero(false);
            number.setAutoRangeStickyZero(false);
            xAxis = number;
        } else {
            SymbolAxis symbols = new SymbolAxis(parameter.name(),
                    values.stream().map(Numbers::value).toArray(String[]::new));
            symbols.setGridBandsVisible(false);
            symbols.setRange(-0.5, values.size() - 0.5);
            xAxis = symbols;
        }
        NumberAxis rate = new NumberAxis("goal met (fraction of runs, 95% Wilson interval)");
        rate.setRange(-0.03, 1.03);
        XYPlot plot = new XYPlot(dataset, xAxis, rate, renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart("Goal rate against " + parameter.name(), JFreeChart.DEFAULT_TITLE_FONT,
                plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        ChartUtils.saveChartAsPNG(file.toFile(), chart, WIDTH, HEIGHT);
        return true;
    }

    /** Where series {@code s} of {@code n} stands beside a value, from -1/2 to 1/2 of the spread. */
    private static double offset(int s, int n) {
        return n == 1 ? 0 : (double) s / (n - 1) - 0.5;
    }
}
