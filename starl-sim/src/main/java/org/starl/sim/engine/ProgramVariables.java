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
        for (Field field : program.getClass().getDeclaredFields()) {
            if (Modifier.isStatic(field.getModifiers()) || field.isSynthetic()) {
                continue;
            }
            String name = starlName(field.getName());
            try {
                field.setAccessible(true);
                values.put(name, String.valueOf(field.get(program)));
            } catch (ReflectiveOperationException | RuntimeException e) {
                // A field the JVM will not let us read is left out: the view is best effort.
                values.put(name, "?");
            }
        }
        return values;
    }

    /** The StarL name of a variable's field: {@code class_} is {@code class}. */
    static String starlName(String fieldName) {
        return fieldName.endsWith("_") ? fieldName.substring(0, fieldName.length() - 1) : fieldName;
    }
}
