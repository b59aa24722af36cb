package org.starl.runtime.random;

/**
 * Standard normal draws by the ziggurat method (Marsaglia and Tsang, "The Ziggurat Method for
 * Generating Random Variables", Journal of Statistical Software 5(8), 2000), on 256 layers of
 * equal area under e<sup>-x²/2</sup>. 98.5% of draws cost one 64-bit draw, a table look-up and
 * a multiplication; the polar method it replaced cost two or more uniforms, a logarithm, a
 * square root and a division per pair, and the simulator draws one for every robot a robot
 * senses, in every control step.
 *
 * <p>The layer, the sign and the value come from disjoint bits of the one draw (the layer and
 * the value sharing bits correlates them: Doornik, "An Improved Ziggurat Method to Generate
 * Normal Random Samples", 2005). The tables are built, and the rare wedge and tail tests made,
 * with {@code StrictMath}, whose results the Java specification fixes to the bit, so a seed
 * gives the same normal draws on every JVM and processor.
 */
final class NormalZiggurat {
    private static final int LAYERS = 256;
    /** Where the base layer's rectangle ends and the tail begins. */
    static final double TAIL_START = 3.6541528853610088;
    /** The area of each layer (the base's rectangle and the tail beyond it together). */
    private static final double LAYER_AREA = 4.92867323399e-3;
    private static final double DOUBLE_UNIT = 0x1.0p-53;

    /**
     * {@code WIDTH[i]} is layer i's width: decreasing from the base's (its area over its height)
     * through {@link #TAIL_START} to {@code WIDTH[LAYERS] = 0} at the peak.
     */
    private static final double[] WIDTH = new double[LAYERS + 1];
    /** {@code HEIGHT[i] = e^(-WIDTH[i]²/2)}: layer i spans the heights from HEIGHT[i] to HEIGHT[i + 1]. */
    private static final double[] HEIGHT = new double[LAYERS + 1];

    static {
        WIDTH[0] = LAYER_AREA / density(TAIL_START);
        WIDTH[1] = TAIL_START;
        for (int i = 1; i < LAYERS - 1; i++) {
            WIDTH[i + 1] = StrictMath.sqrt(-2 * StrictMath.log(LAYER_AREA / WIDTH[i] + density(WIDTH[i])));
        }
        // The last layer reaches the peak: the recurrence would put its top a hair above 1.
        WIDTH[LAYERS] = 0;
        for (int i = 0; i <= LAYERS; i++) {
            HEIGHT[i] = density(WIDTH[i]);
        }
        HEIGHT[0] = 0;
    }

    private NormalZiggurat() {
    }

    /** One standard normal draw from {@code random}. */
    static double sample(RandomSource random) {
        while (true) {
            long bits = random.nextLong();
            int layer = (int) bits & (LAYERS - 1);
            double sign = (bits & LAYERS) == 0 ? 1 : -1;
            double x = (bits >>> 11) * DOUBLE_UNIT * WIDTH[layer];
            if (x < WIDTH[layer + 1]) {
                // Under the next layer's width: surely under the curve.
                return sign * x;
            }
            if (layer == 0) {
                return sign * tail(random);
            }
            // In the wedge between the layer's rectangle and the curve: a point at a uniform height decides.
            double y = HEIGHT[layer] + random.nextDouble() * (HEIGHT[layer + 1] - HEIGHT[layer]);
            if (y < density(x)) {
                return sign * x;
            }
        }
    }

    /** A draw from the normal's tail beyond {@link #TAIL_START} (Marsaglia, 1964). */
    static double tail(RandomSource random) {
        double x;
        double y;
        do {
            // 1 - u lies in (0, 1]: its logarithm is finite.
            x = -StrictMath.log(1 - random.nextDouble()) / TAIL_START;
            y = -StrictMath.log(1 - random.nextDouble());
        } while (2 * y < x * x);
        return TAIL_START + x;
    }

    private static double density(double x) {
        return StrictMath.exp(-0.5 * x * x);
    }
}
