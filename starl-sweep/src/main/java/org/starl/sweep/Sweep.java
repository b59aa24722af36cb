package org.starl.sweep;

import java.nio.file.Path;
import java.util.List;

/**
 * A checked sweep: its runs, in order, each a scenario with settings and a seed, and the goal
 * every run is judged by. Made by {@link SweepLoader}.
 *
 * @param name      the sweep's name
 * @param file      the sweep file
 * @param scenarios the files of the scenarios it varies
 * @param goal      what every run must do (each scenario may add conditions of its own: {@link RunSpec#goal()})
 * @param schema    the columns of its results table
 * @param runs      every run, numbered from 0 in this order
 */
public record Sweep(String name, Path file, List<Path> scenarios, Goal goal, RowSchema schema, List<RunSpec> runs) {
    public Sweep {
        scenarios = List.copyOf(scenarios);
        runs = List.copyOf(runs);
    }
}
