package org.starl.runtime.geom;

import java.util.AbstractList;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.RandomAccess;
import org.starl.runtime.util.Lists;

/**
 * An unsafe set: StarL's {@code Obstacles} value, what {@code getObstacles()} returns and
 * {@code ball}, {@code column} and {@code union} build.
 */
public record Obstacles(List<Obstacle> items) {

    /** The empty set: what {@code doReachAvoid(p, 0)} avoids. */
    public static final Obstacles NONE = new Obstacles(Lists.of());

    /** Copies the list (unmodifiable, as {@link Lists#copyOf} makes them: no null elements). */
    public Obstacles {
        items = new ObstacleArray(items);
    }

    /**
     * The obstacles in an array of their own: distances are measured millions of times a
     * simulated minute, and through an unmodifiable wrapper of a general list each element is
     * fetched by a call the JIT cannot resolve (the wrapper wraps every kind of list, so its
     * call sites see them all); an unmodifiable list for everything else, equal to any list
     * of the same elements.
     */
    private static final class ObstacleArray extends AbstractList<Obstacle> implements RandomAccess {
        private final Obstacle[] array;

        ObstacleArray(List<Obstacle> items) {
            array = items.toArray(new Obstacle[0]);
            for (Obstacle obstacle : array) {
                Objects.requireNonNull(obstacle, "lists hold no null elements");
            }
        }

        @Override
        public Obstacle get(int index) {
            return array[index];
        }

        @Override
        public int size() {
            return array.length;
        }
    }

    /** Distance from {@code p} to the nearest obstacle; infinite for the empty set. */
    public double distanceMm(ItemPosition p, int dims) {
        double best = Double.POSITIVE_INFINITY;
        for (Obstacle obstacle : ((ObstacleArray) items).array) {
            best = Math.min(best, obstacle.distanceMm(p, dims));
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
