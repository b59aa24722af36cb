package org.starl.sweep;

/**
 * One column of the results table: its name (lower case, letters, digits and {@code _}), its
 * type, and what it holds, as docs/sweeps.md lists them. The same columns, in the same order,
 * are written by the local sweep (DuckDB, then Parquet) and by the Spark job (Parquet), so one
 * report reads both.
 *
 * @param name        the column's SQL name
 * @param type        its type
 * @param description what it holds, for the docs and {@code starl sweep query}
 */
public record Column(String name, Type type, String description) {
    /** The column types the table uses; each maps to one DuckDB, Parquet and Spark type. */
    public enum Type {
        /** 32-bit integer: DuckDB {@code INTEGER}, Parquet {@code INT32}, Spark {@code IntegerType}. */
        INTEGER("INTEGER"),
        /** 64-bit integer: DuckDB {@code BIGINT}, Parquet {@code INT64}, Spark {@code LongType}. */
        BIGINT("BIGINT"),
        /** 64-bit float: DuckDB {@code DOUBLE}, Parquet {@code DOUBLE}, Spark {@code DoubleType}. */
        DOUBLE("DOUBLE"),
        /** DuckDB {@code BOOLEAN}, Parquet {@code BOOLEAN}, Spark {@code BooleanType}. */
        BOOLEAN("BOOLEAN"),
        /** UTF-8 text: DuckDB {@code VARCHAR}, Parquet {@code BYTE_ARRAY (STRING)}, Spark {@code StringType}. */
        VARCHAR("VARCHAR");

        private final String sql;

        Type(String sql) {
            this.sql = sql;
        }

        /** The type as DuckDB's SQL spells it. */
        public String sql() {
            return sql;
        }

        /** The Java class of a non-null value of this type in a {@link RunRow}. */
        public Class<?> javaType() {
            return switch (this) {
                case INTEGER -> Integer.class;
                case BIGINT -> Long.class;
                case DOUBLE -> Double.class;
                case BOOLEAN -> Boolean.class;
                case VARCHAR -> String.class;
            };
        }
    }

    public Column {
        if (!name.matches("[a-z][a-z0-9_]*")) {
            throw new IllegalArgumentException("not a column name: " + name);
        }
    }
}
