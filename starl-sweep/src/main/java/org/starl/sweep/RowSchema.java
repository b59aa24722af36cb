package org.starl.sweep;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The columns of a sweep's results table, in order: the run's identity, one column per swept
 * key path (its {@link #parameterColumns()}), then the measures. The fixed columns are
 * {@link #LEADING} and {@link #MEASURES}; only the parameter columns differ between sweeps.
 */
public final class RowSchema {
    /** The run's identity: which run, of which scenario, with which seed. */
    public static final List<Column> LEADING = List.of(
            new Column("run", Column.Type.INTEGER, "the run's number in the sweep, from 0"),
            new Column("run_key", Column.Type.VARCHAR,
                    "the run's scenario file, seed and settings as one JSON text: what identifies it on a resume"),
            new Column("scenario", Column.Type.VARCHAR, "the scenario's name"),
            new Column("scenario_file", Column.Type.VARCHAR, "the scenario file, relative to the sweep file"),
            new Column("app", Column.Type.VARCHAR, "the program(s) the robots run, by file name, joined by '+'"),
            new Column("team", Column.Type.VARCHAR,
                    "the team: each platform with its number of robots, e.g. 'irobot-create x2 + ardrone2 x2'"),
            new Column("robots", Column.Type.INTEGER, "the number of robots"),
            new Column("seed", Column.Type.BIGINT, "the run's seed"));

    /** What each run measured, from its trace and the checker's verdict on it. */
    public static final List<Column> MEASURES = List.of(
            new Column("ended", Column.Type.VARCHAR,
                    "how the run ended: 'allDone' (every robot done, nothing pending) or 'until' (the time limit)"),
            new Column("end_s", Column.Type.DOUBLE, "the virtual time at the end of the run, s"),
            new Column("all_done_s", Column.Type.DOUBLE, "the time to allDone, s; null if the run did not get there"),
            new Column("stopped", Column.Type.INTEGER, "programs that stopped on a run-time error"),
            new Column("messages_sent", Column.Type.BIGINT, "radio messages sent"),
            new Column("messages_lost", Column.Type.BIGINT, "radio messages lost"),
            new Column("smallest_gap_mm", Column.Type.DOUBLE,
                    "the smallest gap between two robots' bodies, mm (as starl check reports it); null with one robot"),
            new Column("violations", Column.Type.INTEGER, "the checker's violations of D1, D2, F1, F2 and A1, in all"),
            new Column("d1", Column.Type.INTEGER, "violations of D1"),
            new Column("d2", Column.Type.INTEGER, "violations of D2"),
            new Column("f1", Column.Type.INTEGER, "violations of F1"),
            new Column("f2", Column.Type.INTEGER, "violations of F2"),
            new Column("a1", Column.Type.INTEGER, "violations of A1"),
            new Column("goal_met", Column.Type.BOOLEAN, "true if every condition of the sweep's goal held"),
            new Column("goal_missed", Column.Type.VARCHAR, "the goal's conditions that did not hold; null if it was met"),
            new Column("wall_s", Column.Type.DOUBLE, "the run's wall time, s (the only column that differs between machines)"),
            new Column("trace", Column.Type.VARCHAR, "the kept trace, relative to the sweep's directory; null if not kept"));

    private final List<Column> parameters;
    private final List<Column> all;

    /** A schema with these parameter columns between the leading ones and the measures. */
    public RowSchema(List<Column> parameterColumns) {
        this.parameters = List.copyOf(parameterColumns);
        List<Column> columns = new ArrayList<>(LEADING);
        columns.addAll(parameters);
        columns.addAll(MEASURES);
        for (int i = 0; i < columns.size(); i++) {
            for (int j = 0; j < i; j++) {
                if (columns.get(i).name().equals(columns.get(j).name())) {
                    throw new IllegalArgumentException("two columns are named " + columns.get(i).name());
                }
            }
        }
        this.all = Collections.unmodifiableList(columns);
    }

    /** Every column, in order. */
    public List<Column> columns() {
        return all;
    }

    /** The columns of the swept key paths, in the order the sweep file gives them. */
    public List<Column> parameterColumns() {
        return parameters;
    }

    /** The position of the column {@code name}, or -1. */
    public int indexOf(String name) {
        for (int i = 0; i < all.size(); i++) {
            if (all.get(i).name().equals(name)) {
                return i;
            }
        }
        return -1;
    }
}
