package org.starl.sim.engine;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.starl.runtime.dsm.MwVariable;
import org.starl.runtime.dsm.SwVariable;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.program.StarlProgram;

/**
 * A compiled program's variables, read for a viewer and for the trace's recorded variables. A
 * compiled program declares its variables as instance fields of its own class (StarlProgram's
 * contract), so they are read by reflection rather than by widening the runtime's API for a
 * debugging aid. The field of a StarL variable {@code x} is named {@code x_} (so that no StarL
 * name can clash with a Java or runtime name); the viewer and the trace use the StarL name.
 * This class is the one place that maps the generated code's fields back to StarL names.
 */
final class ProgramVariables {
    private ProgramVariables() {
    }

    /** One variable of a running program under its StarL name: where its field is, to read it again and again. */
    static final class Variable {
        private final String name;
        private final Object holder;
        private final Field field;

        private Variable(String name, Object holder, Field field) {
            this.name = name;
            this.holder = holder;
            this.field = field;
        }

        /** Its StarL name. */
        String name() {
            return name;
        }

        /** True for a {@code sharedsw} or {@code sharedmw} variable, whose changes the trace has as {@code shared} events. */
        boolean shared() {
            return SwVariable.class.isAssignableFrom(field.getType()) || MwVariable.class.isAssignableFrom(field.getType());
        }

        /**
         * Its value now as the trace writes values (those of the {@code shared} event): an Int a
         * {@code Long}, a Float a {@code Double}, a Bool a {@code Boolean}, a String, an
         * ItemPosition, an Obstacles value (written as the trace's obstacles), an enum value its
         * StarL name, a list a new list of such values; anything else (a large enum's table value) its text. A copy, so that a later change of the program's list does not change it.
         */
        Object traceValue() {
            try {
                return asTraced(field.get(holder));
            } catch (IllegalAccessException e) {
                throw new IllegalStateException("cannot read " + name + ": " + e.getMessage(), e);
            }
        }
    }

    /** The variables as the viewer shows them: StarL name to value, as text, in source order. */
    static Map<String, String> of(StarlProgram program) {
        Map<String, String> values = new LinkedHashMap<>();
        read(program, program.getClass(), (name, holder, field) -> {
            try {
                values.put(name, String.valueOf(field.get(holder)));
            } catch (ReflectiveOperationException | RuntimeException e) {
                // A field the JVM will not let us read is left out: the view is best effort.
                values.put(name, "?");
            }
        });
        return values;
    }

    /** The program's variables (the fields of StarL variables only), by StarL name, in source order. */
    static Map<String, Variable> variables(StarlProgram program) {
        Map<String, Variable> variables = new LinkedHashMap<>();
        read(program, program.getClass(), (name, holder, field) -> {
            if (field.getName().endsWith("_")) {
                variables.put(name, new Variable(name, holder, field));
            }
        });
        return variables;
    }

    /** Told of each field that is a variable or shows in the viewer: its StarL name, the object holding it, the field. */
    private interface FieldVisitor {
        void visit(String name, Object holder, Field field);
    }

    /**
     * The variables held in {@code object}'s fields. A program of very many variables keeps
     * those past the first 20,000 in objects of classes nested in it, held in fields such
     * as {@code variables2}: their fields are read in place.
     */
    private static void read(Object object, Class<?> programClass, FieldVisitor visitor) {
        for (Field field : object.getClass().getDeclaredFields()) {
            if (Modifier.isStatic(field.getModifiers()) || field.isSynthetic()) {
                continue;
            }
            String name = starlName(field.getName());
            Object value;
            try {
                field.setAccessible(true);
                value = field.get(object);
            } catch (ReflectiveOperationException | RuntimeException e) {
                visitor.visit(name, object, field);
                continue;
            }
            if (value != null && holdsVariables(field, programClass)) {
                read(value, programClass, visitor);
            } else {
                visitor.visit(name, object, field);
            }
        }
    }

    /**
     * True for a field that holds an object of more variables: not a variable's own field
     * (whose name ends in an underscore) and of a class nested in the program that is no enum.
     */
    private static boolean holdsVariables(Field field, Class<?> programClass) {
        Class<?> type = field.getType();
        return !field.getName().endsWith("_") && type.getDeclaringClass() == programClass && !type.isEnum();
    }

    /** The StarL name of a variable's field: {@code class_} is {@code class}. */
    static String starlName(String fieldName) {
        return fieldName.endsWith("_") ? fieldName.substring(0, fieldName.length() - 1) : fieldName;
    }

    private static Object asTraced(Object value) {
        if (value instanceof Long || value instanceof Double || value instanceof Boolean || value instanceof String
                || value instanceof ItemPosition || value instanceof Obstacles) {
            return value;
        }
        if (value instanceof Integer i) {
            return i.longValue();
        }
        if (value instanceof Enum<?> e) {
            // Its StarL name: a constant renamed for Java (new_) prints as the program spells it.
            return e.toString();
        }
        if (value instanceof List<?> list) {
            List<Object> copy = new ArrayList<>(list.size());
            for (Object item : list) {
                copy.add(asTraced(item));
            }
            return Collections.unmodifiableList(copy);
        }
        return String.valueOf(value);
    }
}
