package org.starl.sweep.report;

import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.starl.sweep.Column;
import org.starl.sweep.ResultsException;
import org.starl.sweep.ResultsSource;

/**
 * What the report needs of one run: its group (app, team, and the value of each parameter
 * column: a {@link Double} for a number, a {@link String} for a text, or null) and its measures.
 *
 * @param app         the program(s) the robots ran
 * @param team        the team
 * @param parameters  the value of each parameter column, in the source's order
 * @param ended       how the run ended: {@code allDone} or {@code until}
 * @param allDoneS    the time to allDone, s; null if the run did not get there
 * @param violations  the checker's violations, in all (a null counts as none)
 * @param goalMet     whether the sweep's goal held (a null counts as not)
 */
record ReportRun(String app, String team, List<Object> parameters, String ended, Double allDoneS,
        long violations, boolean goalMet) {
    /** How a run that reached allDone says so in {@code ended}. */
    static final String ALL_DONE = "allDone";

    ReportRun {
        parameters = Collections.unmodifiableList(new ArrayList<>(parameters));
    }

    /** Whether the run reached allDone: it has a time to finish. */
    boolean finished() {
        return allDoneS != null;
    }

    /** Whether a parameter column's values are numbers, drawn on a numeric axis. */
    static boolean numeric(Column column) {
        return switch (column.type()) {
            case INTEGER, BIGINT, DOUBLE -> true;
            case BOOLEAN, VARCHAR -> false;
        };
    }

    /** Every run of the source, in the order the table gives them. */
    static List<ReportRun> readAll(ResultsSource source) throws ResultsException {
        List<Column> parameters = source.parameterColumns();
        StringBuilder sql = new StringBuilder("SELECT app, team, ended, all_done_s, violations, goal_met");
        for (Column column : parameters) {
            sql.append(", \"").append(column.name()).append('"');
        }
        sql.append(" FROM ").append(ResultsSource.TABLE);
        List<ReportRun> runs = new ArrayList<>();
        try (Statement statement = source.connection().createStatement();
                ResultSet rows = statement.executeQuery(sql.toString())) {
            while (rows.next()) {
                List<Object> values = new ArrayList<>(parameters.size());
                for (int p = 0; p < parameters.size(); p++) {
                    Object value = rows.getObject(7 + p);
                    if (value == null) {
                        values.add(null);
                    } else if (numeric(parameters.get(p))) {
                        values.add(((Number) value).doubleValue());
                    } else {
                        values.add(String.valueOf(value));
                    }
                }
                double allDone = rows.getDouble(4);
                Double allDoneS = rows.wasNull() ? null : allDone;
                long violations = rows.getLong(5);
                runs.add(new ReportRun(rows.getString(1), rows.getString(2), values, rows.getString(3), allDoneS,
                        violations, rows.getBoolean(6)));
            }
        } catch (SQLException e) {
            throw new ResultsException(ResultsException.Kind.INVALID, source.origin() + ": cannot be read: " + e.getMessage());
        }
        return runs;
    }
}
