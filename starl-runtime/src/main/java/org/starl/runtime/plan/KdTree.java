package org.starl.runtime.plan;

import java.util.Arrays;

/**
 * Nearest-neighbour search over points added one at a time: an unbalanced k-d tree in 2 or 3
 * dimensions (RRT samples arrive in random order, which keeps it shallow in expectation).
 * Stores coordinates in flat arrays to stay cache-friendly; points are named by their index.
 */
final class KdTree {
    private final int dims;
    private double[] coordinates;
    private int[] left;
    private int[] right;
    private int size;

    private int bestIndex;
    private double bestDistanceSquared;

    KdTree(int dims, int initialCapacity) {
        this.dims = dims;
        int capacity = Math.max(16, initialCapacity);
        coordinates = new double[capacity * dims];
        left = new int[capacity];
        right = new int[capacity];
    }

    int size() {
        return size;
    }

    /** Adds a point and returns its index (0, 1, 2, ... in the order added). */
    int add(double x, double y, double z) {
        ensureCapacity();
        int index = size++;
        coordinates[index * dims] = x;
        coordinates[index * dims + 1] = y;
        if (dims == 3) {
            coordinates[index * dims + 2] = z;
        }
        left[index] = -1;
        right[index] = -1;
        if (index == 0) {
            return index;
        }
        int node = 0;
        int depth = 0;
        while (true) {
            int axis = depth % dims;
            boolean goLeft = coordinates[index * dims + axis] < coordinates[node * dims + axis];
            int child = goLeft ? left[node] : right[node];
            if (child < 0) {
                if (goLeft) {
                    left[node] = index;
                } else {
                    right[node] = index;
                }
                return index;
            }
            node = child;
            depth++;
        }
    }

    /** The index of the point nearest to (x, y, z); the tree must not be empty. */
    int nearest(double x, double y, double z) {
        if (size == 0) {
            throw new IllegalStateException("nearest() on an empty tree");
        }
        bestIndex = -1;
        bestDistanceSquared = Double.POSITIVE_INFINITY;
        search(0, 0, x, y, z);
        return bestIndex;
    }

    private void search(int node, int depth, double x, double y, double z) {
        if (node < 0) {
            return;
        }
        double dx = coordinates[node * dims] - x;
        double dy = coordinates[node * dims + 1] - y;
        double dz = dims == 3 ? coordinates[node * dims + 2] - z : 0;
        double distanceSquared = dx * dx + dy * dy + dz * dz;
        // The first node always counts: far-off points (a fix of 1e200 mm) square to infinity, and
        // "nearer than infinity" would otherwise find none.
        if (distanceSquared < bestDistanceSquared || bestIndex < 0) {
            bestDistanceSquared = distanceSquared;
            bestIndex = node;
        }
        int axis = depth % dims;
        double query = axis == 0 ? x : axis == 1 ? y : z;
        double split = query - coordinates[node * dims + axis];
        int near = split < 0 ? left[node] : right[node];
        int far = split < 0 ? right[node] : left[node];
        search(near, depth + 1, x, y, z);
        if (split * split < bestDistanceSquared) {
            search(far, depth + 1, x, y, z);
        }
    }

    private void ensureCapacity() {
        if (size == left.length) {
            int capacity = size * 2;
            coordinates = Arrays.copyOf(coordinates, capacity * dims);
            left = Arrays.copyOf(left, capacity);
            right = Arrays.copyOf(right, capacity);
        }
    }
}
