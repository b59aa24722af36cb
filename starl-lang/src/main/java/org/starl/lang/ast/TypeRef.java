package org.starl.lang.ast;

import java.util.List;
import org.starl.lang.diag.Span;

/** A type as written in the source. */
public sealed interface TypeRef {

    /** Where it is written. */
    Span span();

    /** {@code Int}, {@code itemposition}, ...: a name followed by {@code listDepth} pairs of {@code []}. */
    record Named(Span span, String name, int listDepth) implements TypeRef {
    }

    /** {@code enum{a, b, c}}. */
    record Enum(Span span, List<Constant> constants) implements TypeRef {
        /** Copies the list. */
        public Enum {
            constants = List.copyOf(constants);
        }
    }

    /** One enum constant and where it is written. */
    record Constant(Span span, String name) {
    }
}
