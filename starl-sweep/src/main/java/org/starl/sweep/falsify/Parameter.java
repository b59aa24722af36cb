package org.starl.sweep.falsify;

import org.starl.sweep.KeyPath;

/**
 * One continuous value of the scenario a search varies: its key path and its range.
 *
 * @param path the scenario value it sets
 * @param low  the least value, included
 * @param high the greatest value, included; above {@code low}
 */
public record Parameter(KeyPath path, double low, double high) {
    /** The value at {@code unit} of the way from {@code low} to {@code high} ({@code unit} in [0, 1], clamped). */
    public double at(double unit) {
        double u = Math.min(1, Math.max(0, unit));
        // The ends exactly: a box's corners are the values the file gives.
        return u == 0 ? low : u == 1 ? high : low + u * (high - low);
    }
}
