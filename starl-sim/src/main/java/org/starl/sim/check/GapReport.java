package org.starl.sim.check;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

/**
 * How close robots came to each other in a trace ({@link RobotGaps}): the smallest gap between
 * two robots' bodies over the run and every overlap. A gap is the distance between the centres
 * less both radii, from the recorded position fixes: it carries the sensor noise, so two robots
 * that touch can show a small overlap that never happened.
 *
 * @param closest  the smallest gap, or null if fewer than two robots ever had a position
 * @param overlaps every episode with a gap below zero, in order of start (then pair)
 */
public record GapReport(Closest closest, List<Overlap> overlaps) {

    /** Copies the list. */
    public GapReport {
        overlaps = List.copyOf(overlaps);
    }

    /**
     * The smallest gap: robots {@code robotA < robotB}, {@code gapMm} (negative for an overlap)
     * at {@code tS}, the first moment it was seen.
     */
    public record Closest(int robotA, int robotB, double gapMm, double tS) {
        /** {@code 12.345 mm, robots 0 and 2 at 17.350 s}. */
        @Override
        public String toString() {
            return String.format(Locale.ROOT, "%.3f mm, robots %d and %d at %.3f s", gapMm, robotA, robotB, tS);
        }
    }

    /**
     * Robots {@code robotA < robotB} overlapped (gap below zero) from {@code startS} until
     * {@code endS}, the first moment they were apart again; {@code open} if they still overlapped
     * when the trace ended ({@code endS} is then the trace's end). {@code depthMm} is the deepest
     * overlap (positive: the gap was {@code -depthMm}), first reached at {@code deepestS}.
     */
    public record Overlap(int robotA, int robotB, double startS, double endS, boolean open, double depthMm,
                          double deepestS) {
        /** {@code robots 0 and 1 from 12.300 s to 12.850 s, deepest 4.213 mm at 12.500 s}. */
        @Override
        public String toString() {
            return String.format(Locale.ROOT, "robots %d and %d from %.3f s to %.3f s%s, deepest %.3f mm at %.3f s",
                    robotA, robotB, startS, endS, open ? " (the end of the trace)" : "", depthMm, deepestS);
        }
    }

    /** The depth of the deepest overlap, 0 if none. */
    public double deepestOverlapMm() {
        double deepest = 0;
        for (Overlap overlap : overlaps) {
            deepest = Math.max(deepest, overlap.depthMm());
        }
        return deepest;
    }

    /** The overlaps deeper than {@code mm}, in order of start. */
    public List<Overlap> deeperThan(double mm) {
        List<Overlap> deeper = new ArrayList<>();
        for (Overlap overlap : overlaps) {
            if (overlap.depthMm() > mm) {
                deeper.add(overlap);
            }
        }
        return deeper;
    }

    /** At most {@code limit} overlaps, the deepest first (ties: the earlier first). */
    public List<Overlap> deepest(int limit) {
        List<Overlap> sorted = new ArrayList<>(overlaps);
        sorted.sort(Comparator.comparingDouble(Overlap::depthMm).reversed().thenComparingDouble(Overlap::startS)
                .thenComparingInt(Overlap::robotA).thenComparingInt(Overlap::robotB));
        return sorted.subList(0, Math.min(limit, sorted.size()));
    }
}
