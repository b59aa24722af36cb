package org.starl.lang.ast;

import java.util.List;

/** A parsed StarL program: its top-level items in source order. */
public record Program(List<Item> items) {

    /** Copies the list. */
    public Program {
        items = List.copyOf(items);
    }
}
