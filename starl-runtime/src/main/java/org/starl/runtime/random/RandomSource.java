package org.starl.runtime.random;

/**
 * A seeded, splittable source of random numbers: SplitMix64 (Steele, Lea and Flood,
 * "Fast splittable pseudorandom number generators", OOPSLA 2014).
 *
 * <p>Written out here rather than borrowed from the JDK so that a seed gives the same
 * numbers on every JVM and on Android: a simulation's trace depends on it. The bits, the
 * integers and the uniform doubles are the same everywhere; {@link #nextGaussian} goes through
 * {@code Math.log}, which the JDK may compute to a last bit of its own on another processor.
 * Not thread-safe; each robot and each component that draws gets its own, split from its parent.
 */
public final class RandomSource {
    private static final long GOLDEN_GAMMA = 0x9e3779b97f4a7c15L;
    private static final double DOUBLE_UNIT = 0x1.0p-53;

    private long state;
    private boolean hasSpareGaussian;
    private double spareGaussian;

    private RandomSource(long state) {
        this.state = state;
    }

    /** A source whose whole sequence is determined by {@code seed}. */
    public static RandomSource seeded(long seed) {
        return new RandomSource(mix(seed));
    }

    /**
     * A new, independent source derived from this one's next draw. Splitting in a fixed order
     * (robot 0, 1, 2, ...) gives every robot a reproducible stream of its own.
     */
    public RandomSource split() {
        return new RandomSource(mix(nextLong() ^ 0x5851f42d4c957f2dL));
    }

    /** The next 64 random bits. */
    public long nextLong() {
        state += GOLDEN_GAMMA;
        return mix(state);
    }

    /** Uniform in [0, 1). */
    public double nextDouble() {
        return (nextLong() >>> 11) * DOUBLE_UNIT;
    }

    /** Uniform in [min, max). */
    public double nextDouble(double min, double max) {
        return min + (max - min) * nextDouble();
    }

    /** Uniform in [0, bound); {@code bound} must be positive. */
    public int nextInt(int bound) {
        if (bound <= 0) {
            throw new IllegalArgumentException("bound must be positive, was " + bound);
        }
        // Lemire's multiply-and-reject: unbiased, rarely loops.
        long threshold = (1L << 32) % bound;
        while (true) {
            long bits = nextLong() >>> 32;
            long product = bits * bound;
            if ((product & 0xffffffffL) >= threshold) {
                return (int) (product >>> 32);
            }
        }
    }

    /** True with probability {@code p} (clamped to [0, 1]). */
    public boolean chance(double p) {
        return nextDouble() < p;
    }

    /** Standard normal, by Marsaglia's polar method. */
    public double nextGaussian() {
        if (hasSpareGaussian) {
            hasSpareGaussian = false;
            return spareGaussian;
        }
        double u;
        double v;
        double s;
        do {
            u = 2 * nextDouble() - 1;
            v = 2 * nextDouble() - 1;
            s = u * u + v * v;
        } while (s >= 1 || s == 0);
        double scale = Math.sqrt(-2 * Math.log(s) / s);
        spareGaussian = v * scale;
        hasSpareGaussian = true;
        return u * scale;
    }

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
        z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
        return z ^ (z >>> 31);
    }
}
