package org.starl.sweep;

import static org.assertj.core.api.Assertions.assertThat;

import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.Statement;
import org.junit.jupiter.api.Test;

/** DuckDB's native library loads on this machine: everything that reads a sweep's table needs it. */
class DuckDbLoadsTest {
    @Test
    void anInMemoryDatabaseAnswers() throws Exception {
        try (Connection connection = DriverManager.getConnection("jdbc:duckdb:");
                Statement statement = connection.createStatement();
                ResultSet result = statement.executeQuery("SELECT 6 * 7 AS answer, version() AS v")) {
            assertThat(result.next()).isTrue();
            assertThat(result.getInt("answer")).isEqualTo(42);
            assertThat(result.getString("v")).isNotBlank();
        }
    }
}
