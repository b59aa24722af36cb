package org.starl.sim.engine;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.LinkedHashMap;
import java.util.Map;
import org.starl.runtime.program.StarlProgram;

/**
 * A compiled program's variables, read for a viewer. A compiled program declares its variables
 * as instance fields of its own class (StarlProgram's contract), so they are read by
 * reflection rather than by widening the runtime's API for a debugging aid. The field of a
 * StarL variable {@code x} is named {@code x_} (so that no StarL name can clash with a Java
 * or runtime name); the viewer shows the StarL name.
 */
final class ProgramVariables {
    private ProgramVariables() {
    }

    static Map<String, String> of(StarlProgram program) {
        Map<String, String> values = new LinkedHashMap<>();
        read(program, program.getClass(), values);
        return values;
    }

    /**
     * The variables held in {@code object}'s fields. A program of very many variables keeps
     * those past the first 20,000 in objects of classes nested in it, held in fields such
     * as {@code variables2}: their fields are read in place.
     */
    private static void read(Object object, Class<?> programClass, Map<String, String> values) {
        for (Field field : object.getClass().getDeclaredFields()) {
            if (Modifier.isStatic(field.getModifiers()) || field.isSynthetic()) {
                continue;
            }
            String name = starlName(field.getName());
            try {
                field.setAccessible(true);
                Object value = field.get(object);
                if (value != null && holdsVariables(field, programClass)) {
                    read(value, programClass, values);
                } else {
                    values.put(name, String.valueOf(value));
                }
            } catch (ReflectiveOperationException | RuntimeException e) {
                // A field the JVM will not let us read is left out: the view is best effort.
                values.put(name, "?");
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
}
