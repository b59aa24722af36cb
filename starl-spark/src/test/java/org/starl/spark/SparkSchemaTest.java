package org.starl.spark;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.apache.spark.sql.Dataset;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.types.DataTypes;
import org.apache.spark.sql.types.StructField;
import org.apache.spark.sql.types.StructType;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sweep.Column;
import org.starl.sweep.RowSchema;
import org.starl.sweep.RunRow;

class SparkSchemaTest {
    private static final RowSchema SCHEMA = new RowSchema(List.of(
            new Column("network_loss", Column.Type.DOUBLE, "network.loss"),
            new Column("robots_0_platform", Column.Type.VARCHAR, "robots[0].platform")));

    @Test
    void everyColumnBecomesANullableFieldOfItsSparkTypeInTheSchemasOrder() {
        StructType struct = SparkSchema.of(SCHEMA);

        assertThat(struct.fieldNames()).containsExactlyElementsOf(
                SCHEMA.columns().stream().map(Column::name).toList());
        assertThat(Arrays.stream(struct.fields()).allMatch(StructField::nullable)).isTrue();
        assertThat(struct.apply("run").dataType()).isEqualTo(DataTypes.IntegerType);
        assertThat(struct.apply("seed").dataType()).isEqualTo(DataTypes.LongType);
        assertThat(struct.apply("network_loss").dataType()).isEqualTo(DataTypes.DoubleType);
        assertThat(struct.apply("goal_met").dataType()).isEqualTo(DataTypes.BooleanType);
        assertThat(struct.apply("robots_0_platform").dataType()).isEqualTo(DataTypes.StringType);
        assertThat(struct.apply("messages_sent").dataType()).isEqualTo(DataTypes.LongType);
    }

    @Test
    void rowsComeBackFromParquetWithTheSameSchemaAndValuesNullsIncluded(@TempDir Path dir) {
        List<RunRow> rows = List.of(rowOf(0, false), rowOf(1, true));
        StructType struct = SparkSchema.of(SCHEMA);
        String out = dir.resolve("runs.parquet").toString();

        LocalSpark.session().createDataFrame(rows.stream().map(SparkSchema::rowOf).toList(), struct)
                .write().parquet(out);
        Dataset<Row> back = LocalSpark.session().read().parquet(out).orderBy("run");

        assertThat(back.schema()).isEqualTo(struct);
        List<Row> read = back.collectAsList();
        assertThat(read).hasSize(2);
        for (int i = 0; i < rows.size(); i++) {
            List<Object> values = new ArrayList<>();
            for (int c = 0; c < struct.size(); c++) {
                values.add(read.get(i).get(c));
            }
            assertThat(values).containsExactlyElementsOf(rows.get(i).values());
        }
    }

    /** A row with a value of its column's type in every column, or nulls in every other one. */
    private static RunRow rowOf(int run, boolean withNulls) {
        List<Object> values = new ArrayList<>();
        for (int c = 0; c < SCHEMA.columns().size(); c++) {
            Column column = SCHEMA.columns().get(c);
            if (column.name().equals("run")) {
                values.add(run);
            } else if (withNulls && c % 2 == 1) {
                values.add(null);
            } else {
                values.add(switch (column.type()) {
                    case INTEGER -> run * 100 + c;
                    case BIGINT -> (1L << 40) + c;
                    case DOUBLE -> c + 0.25;
                    case BOOLEAN -> c % 3 == 0;
                    case VARCHAR -> column.name() + " é " + run;
                });
            }
        }
        return new RunRow(SCHEMA, values);
    }
}
