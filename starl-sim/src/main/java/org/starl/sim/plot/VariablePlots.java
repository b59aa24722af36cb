package org.starl.sim.plot;

import java.awt.BasicStroke;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.SymbolAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYStepRenderer;
import org.jfree.data.xy.XYSeries;
import org.starl.sim.trace.RecordedRun;

/**
 * A recorded variable of a run against time, a step per robot that records it: the figures
 * {@code starl plot --var} draws.
 */
public final class VariablePlots {
    private VariablePlots() {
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
            files.add(Charts.write(charts.get(i), dir.resolve("var-" + names.get(i) + ".png")));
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
            XYSeries series = new XYSeries(Charts.label(robot) + " " + name, false, true);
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
            renderer.setSeriesPaint(s, Charts.colour(robot.id()));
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
            axis = Charts.fixedAxis(name, dataset, false);
        }
        XYPlot plot = new XYPlot(dataset, Charts.timeAxis(run), axis, renderer);
        return Charts.chart(run.scenario() + ": " + name + " against time", plot, recording);
    }

}
