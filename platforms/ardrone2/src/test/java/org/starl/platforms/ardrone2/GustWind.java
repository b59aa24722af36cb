package org.starl.platforms.ardrone2;

import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.random.RandomSource;

/**
 * The simulator's wind, re-created for the tests: a constant mean plus, on each horizontal
 * axis, a first-order Gauss–Markov gust with time constant {@link #TIME_CONSTANT_S} and
 * stationary standard deviation {@code gustSigma}, driven by a seeded random source and
 * started from its stationary distribution.
 */
final class GustWind {
    static final double TIME_CONSTANT_S = 2.0;

    private final double meanX;
    private final double meanY;
    private final double sigma;
    private final RandomSource random;
    private double gustX;
    private double gustY;

    /** Wind of {@code meanMmPerS} blowing towards {@code directionRad}, gusts of {@code gustSigmaMmPerS}. */
    GustWind(double meanMmPerS, double directionRad, double gustSigmaMmPerS, RandomSource random) {
        this.meanX = meanMmPerS * Math.cos(directionRad);
        this.meanY = meanMmPerS * Math.sin(directionRad);
        this.sigma = gustSigmaMmPerS;
        this.random = random;
        this.gustX = sigma * random.nextGaussian();
        this.gustY = sigma * random.nextGaussian();
    }

    /** Still air. */
    static GustWind calm() {
        return new GustWind(0, 0, 0, RandomSource.seeded(0));
    }

    /** The wind now. */
    Disturbance now() {
        return new Disturbance(meanX + gustX, meanY + gustY, 0);
    }

    /** Advances the gusts by {@code dtS}: exact discretisation of the Ornstein–Uhlenbeck process. */
    void advance(double dtS) {
        if (sigma == 0) {
            return;
        }
        double decay = Math.exp(-dtS / TIME_CONSTANT_S);
        double spread = sigma * Math.sqrt(1 - decay * decay);
        gustX = decay * gustX + spread * random.nextGaussian();
        gustY = decay * gustY + spread * random.nextGaussian();
    }
}
