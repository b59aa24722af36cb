package org.starl.sweep;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * One row of the results table: a value (or null) per column of its {@link RowSchema}, each of
 * its column's {@link Column.Type#javaType()}.
 */
public record RunRow(RowSchema schema, List<Object> values) {
    public RunRow {
        if (values.size() != schema.columns().size()) {
            throw new IllegalArgumentException(values.size() + " values for " + schema.columns().size() + " columns");
        }
        for (int i = 0; i < values.size(); i++) {
            Object value = values.get(i);
            Column column = schema.columns().get(i);
            if (value != null && !column.type().javaType().isInstance(value)) {
                throw new IllegalArgumentException(column.name() + " is " + column.type() + ", not "
                        + value.getClass().getSimpleName() + " " + value);
            }
        }
        values = Collections.unmodifiableList(new ArrayList<>(values));
    }

    /** The value of the column {@code name}. */
    public Object get(String name) {
        int index = schema.indexOf(name);
        if (index < 0) {
            throw new IllegalArgumentException("no column " + name);
        }
        return values.get(index);
    }

    /** This row with the column {@code name} set to {@code value}. */
    public RunRow with(String name, Object value) {
        int index = schema.indexOf(name);
        if (index < 0) {
            throw new IllegalArgumentException("no column " + name);
        }
        List<Object> changed = new ArrayList<>(values);
        changed.set(index, value);
        return new RunRow(schema, changed);
    }
}
