package org.starl.runtime.geom;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.util.Lists;

/**
 * An unsafe set: StarL's {@code Obstacles} value, what {@code getObstacles()} returns and
 * {@code ball}, {@code column} and {@code union} build.
 */
public record Obstacles(List<Obstacle> items) {

    /** The empty set: what {@code doReachAvoid(p, 0)} avoids. */
    public static final Obstacles NONE = new Obstacles(Lists.of());

    /** Copies the list. */
    public Obstacles {
        items = Lists.copyOf(items);
    }

    /** Distance from {@code p} to the nearest obstacle; infinite for the empty set. */
    public double distanceMm(ItemPosition p, int dims) {
        double best = Double.POSITIVE_INFINITY;
        // By index, not by iterator: the unmodifiable list's iterator wraps whatever list it was
        // made of, and through its shared, megamorphic calls one box's distance cost four times its own.
        for (int i = 0, n = items.size(); i < n; i++) {
            best = Math.min(best, items.get(i).distanceMm(p, dims));
        }
        return best;
    }

    /**
     * The union of this set and {@code other}: this set's obstacles, then the other's. Either
     * may be {@link #NONE}.
     */
    public Obstacles union(Obstacles other) {
        if (other.isEmpty()) {
            return this;
        }
        if (isEmpty()) {
            return other;
        }
        List<Obstacle> both = new ArrayList<>(items.size() + other.items.size());
        both.addAll(items);
        both.addAll(other.items);
        return new Obstacles(both);
    }

    /** True if there are no obstacles. */
    public boolean isEmpty() {
        return items.isEmpty();
    }
}
