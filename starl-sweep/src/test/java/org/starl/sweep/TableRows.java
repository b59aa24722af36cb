package org.starl.sweep;

import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.ResultSetMetaData;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** The rows of a sweep directory's table as a test compares them: by column name, without the wall time. */
final class TableRows {
    private TableRows() {
    }

    /** The rows of {@code dir/results.duckdb}, in run order. */
    static List<Map<String, Object>> ofDatabase(Path dir) throws Exception {
        java.util.Properties readOnly = new java.util.Properties();
        readOnly.setProperty("duckdb.read_only", "true");
        try (Connection connection = DriverManager.getConnection("jdbc:duckdb:" + dir.resolve(ResultsTable.DATABASE),
                readOnly)) {
            return query(connection, "SELECT * FROM runs ORDER BY run");
        }
    }

    /** The rows of {@code dir/runs.parquet}, in run order. */
    static List<Map<String, Object>> ofParquet(Path dir) throws Exception {
        try (Connection connection = DriverManager.getConnection("jdbc:duckdb:")) {
            return query(connection, "SELECT * FROM read_parquet('" + dir.resolve(ResultsTable.PARQUET) + "') ORDER BY run");
        }
    }

    /** {@code row} by column name, without the wall time. */
    static Map<String, Object> of(RunRow row) {
        Map<String, Object> values = new LinkedHashMap<>();
        for (int i = 0; i < row.values().size(); i++) {
            values.put(row.schema().columns().get(i).name(), row.values().get(i));
        }
        values.remove("wall_s");
        return values;
    }

    private static List<Map<String, Object>> query(Connection connection, String sql) throws Exception {
        List<Map<String, Object>> rows = new ArrayList<>();
        try (Statement statement = connection.createStatement(); ResultSet result = statement.executeQuery(sql)) {
            ResultSetMetaData meta = result.getMetaData();
            while (result.next()) {
                Map<String, Object> row = new LinkedHashMap<>();
                for (int c = 1; c <= meta.getColumnCount(); c++) {
                    row.put(meta.getColumnName(c), result.getObject(c));
                }
                row.remove("wall_s");
                rows.add(row);
            }
        }
        return rows;
    }
}
