package org.starl.lang.check;

import java.util.List;

/** A StarL type as the checker knows it. */
public sealed interface Type {

    /** The types without parts. */
    enum Basic implements Type {
        INT("Int"), FLOAT("Float"), BOOL("Bool"), STRING("String"), POSITION("ItemPosition"), OBSTACLES("Obstacles"),
        /** What a function without a result type returns. */
        VOID("no value"),
        /** The type of an expression that already has an error: accepted everywhere, so errors do not cascade. */
        ERROR("?");

        private final String text;

        Basic(String text) {
            this.text = text;
        }

        @Override
        public String toString() {
            return text;
        }
    }

    /**
     * {@code T[]}. Its equality is written out: a record's generated {@code equals} is linked by
     * invokedynamic on its first call, which cost a cold compile some 10-20 ms of its checking
     * (the first record equality in the JVM sets up the linkage's machinery).
     */
    record ListOf(Type element) implements Type {
        @Override
        public boolean equals(Object other) {
            return other instanceof ListOf list && element.equals(list.element);
        }

        @Override
        public int hashCode() {
            return 31 * element.hashCode() + 1;
        }

        @Override
        public String toString() {
            return element + "[]";
        }
    }

    /**
     * An anonymous enum, declared by the top-level variable {@code owner}. Each declaration is
     * its own type, so the class compares by identity.
     */
    final class EnumType implements Type {
        private final String owner;
        private final List<String> constants;

        EnumType(String owner, List<String> constants) {
            this.owner = owner;
            this.constants = List.copyOf(constants);
        }

        /** The variable that declares it. */
        public String owner() {
            return owner;
        }

        /** The constants in order; the first is the zero value. */
        public List<String> constants() {
            return constants;
        }

        @Override
        public String toString() {
            return "enum{" + String.join(", ", constants) + "}";
        }
    }

    /** True for Int and Float. */
    static boolean isNumeric(Type type) {
        return type == Basic.INT || type == Basic.FLOAT;
    }

    /** True if a value of type {@code source} may be stored where {@code target} is expected. */
    static boolean assignable(Type target, Type source) {
        return target == Basic.ERROR || source == Basic.ERROR || target.equals(source)
                || (target == Basic.FLOAT && source == Basic.INT);
    }
}
