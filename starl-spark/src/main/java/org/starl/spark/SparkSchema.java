package org.starl.spark;

import java.util.ArrayList;
import java.util.List;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.RowFactory;
import org.apache.spark.sql.types.DataType;
import org.apache.spark.sql.types.DataTypes;
import org.apache.spark.sql.types.StructField;
import org.apache.spark.sql.types.StructType;
import org.starl.sweep.Column;
import org.starl.sweep.RowSchema;
import org.starl.sweep.RunRow;

/**
 * The results table's columns as Spark sees them: a {@link RowSchema} as a {@link StructType}
 * (same names, same order, every field nullable) and a {@link RunRow} as a Spark {@link Row}.
 * The Java type of each value ({@link Column.Type#javaType()}) is already the external type of
 * the Spark type it maps to, so a row's values go over as they are.
 */
final class SparkSchema {
    private SparkSchema() {
    }

    /** The struct of the table's columns, in the schema's order. */
    static StructType of(RowSchema schema) {
        List<StructField> fields = new ArrayList<>();
        for (Column column : schema.columns()) {
            fields.add(DataTypes.createStructField(column.name(), typeOf(column.type()), true));
        }
        return DataTypes.createStructType(fields);
    }

    /** The Spark type that holds a column of this type. */
    static DataType typeOf(Column.Type type) {
        return switch (type) {
            case INTEGER -> DataTypes.IntegerType;
            case BIGINT -> DataTypes.LongType;
            case DOUBLE -> DataTypes.DoubleType;
            case BOOLEAN -> DataTypes.BooleanType;
            case VARCHAR -> DataTypes.StringType;
        };
    }

    /** The row's values, in its schema's column order, as a Spark row of {@link #of} that schema. */
    static Row rowOf(RunRow row) {
        return RowFactory.create(row.values().toArray());
    }
}
