package org.starl.runtime.util;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * Unmodifiable lists for code that runs on Android 8, where {@code List.of} and
 * {@code List.copyOf} (API level 30) do not exist. Like them, these refuse null elements.
 */
public final class Lists {
    private Lists() {
    }

    /** An unmodifiable copy of {@code elements}. */
    public static <T> List<T> copyOf(Collection<? extends T> elements) {
        List<T> copy = new ArrayList<>(elements);
        for (T element : copy) {
            Objects.requireNonNull(element, "lists hold no null elements");
        }
        return Collections.unmodifiableList(copy);
    }

    /** An unmodifiable list of {@code elements}. */
    @SafeVarargs
    public static <T> List<T> of(T... elements) {
        return copyOf(Arrays.asList(elements));
    }
}
