package org.starl.runtime.dsm;

import java.util.List;
import java.util.Objects;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.util.Lists;

/**
 * The type of a shared variable's value and its Java representation: {@code Int} is
 * {@link Long}, {@code Float} is {@link Double}, {@code Bool} is {@link Boolean},
 * {@code String} is {@link String}, {@code ItemPosition} is {@link ItemPosition}, and
 * {@code T[]} is an unmodifiable {@link List} of T.
 *
 * @param <T> the Java type of values
 */
public final class ValueType<T> {
    /** The kinds of value, with their tag on the wire. */
    public enum Kind {
        INT(1), FLOAT(2), BOOL(3), STRING(4), POSITION(5), LIST(6);

        private final int tag;

        Kind(int tag) {
            this.tag = tag;
        }

        /** The byte that introduces a value of this kind on the wire. */
        public int tag() {
            return tag;
        }
    }

    /** StarL {@code Int}. */
    public static final ValueType<Long> INT = new ValueType<>(Kind.INT, null, 0L);
    /** StarL {@code Float}. */
    public static final ValueType<Double> FLOAT = new ValueType<>(Kind.FLOAT, null, 0.0);
    /** StarL {@code Bool}. */
    public static final ValueType<Boolean> BOOL = new ValueType<>(Kind.BOOL, null, false);
    /** StarL {@code String}. */
    public static final ValueType<String> STRING = new ValueType<>(Kind.STRING, null, "");
    /** StarL {@code ItemPosition}. */
    public static final ValueType<ItemPosition> POSITION = new ValueType<>(Kind.POSITION, null, ItemPosition.ORIGIN);

    private final Kind kind;
    private final ValueType<?> element;
    private final T zero;

    private ValueType(Kind kind, ValueType<?> element, T zero) {
        this.kind = kind;
        this.element = element;
        this.zero = zero;
    }

    /** StarL {@code T[]}: a list of {@code element}. */
    public static <E> ValueType<List<E>> listOf(ValueType<E> element) {
        return new ValueType<>(Kind.LIST, element, Lists.of());
    }

    /** This type's kind. */
    public Kind kind() {
        return kind;
    }

    /** The element type of a list type; null for the others. */
    public ValueType<?> element() {
        return element;
    }

    /** The zero value: 0, 0.0, false, "", the origin, the empty list. */
    public T zero() {
        return zero;
    }

    /**
     * Checks that {@code value} is of this type and returns it in its stored form
     * (lists copied to unmodifiable lists, recursively).
     *
     * @throws IllegalArgumentException if it is not
     */
    @SuppressWarnings("unchecked")
    public T canonical(Object value) {
        return (T) canonicalOf(this, value);
    }

    /** True if {@code value} is a value of this type. */
    public boolean accepts(Object value) {
        try {
            canonicalOf(this, value);
            return true;
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    private static Object canonicalOf(ValueType<?> type, Object value) {
        Objects.requireNonNull(value, "a shared value cannot be null");
        boolean matches = switch (type.kind) {
            case INT -> value instanceof Long;
            case FLOAT -> value instanceof Double;
            case BOOL -> value instanceof Boolean;
            case STRING -> value instanceof String;
            case POSITION -> value instanceof ItemPosition;
            case LIST -> value instanceof List<?>;
        };
        if (!matches) {
            throw new IllegalArgumentException("expected a value of type " + type + ", got "
                    + value.getClass().getSimpleName());
        }
        if (type.kind != Kind.LIST) {
            return value;
        }
        List<?> list = (List<?>) value;
        Object[] copy = new Object[list.size()];
        for (int i = 0; i < copy.length; i++) {
            copy[i] = canonicalOf(type.element, list.get(i));
        }
        return Lists.of(copy);
    }

    @Override
    public boolean equals(Object other) {
        return other instanceof ValueType<?> that && kind == that.kind && Objects.equals(element, that.element);
    }

    @Override
    public int hashCode() {
        return Objects.hash(kind, element);
    }

    /** The StarL spelling: {@code Int}, {@code ItemPosition[]}, ... */
    @Override
    public String toString() {
        return switch (kind) {
            case INT -> "Int";
            case FLOAT -> "Float";
            case BOOL -> "Bool";
            case STRING -> "String";
            case POSITION -> "ItemPosition";
            case LIST -> element + "[]";
        };
    }
}
