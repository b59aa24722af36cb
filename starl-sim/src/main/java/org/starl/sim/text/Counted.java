package org.starl.sim.text;

import java.util.Locale;

/** A count and its noun, singular for one: {@code 1 robot}, {@code 2 robots}, {@code 1,000 robots}. */
public final class Counted {
    private Counted() {
    }

    /** {@code n} and {@code noun}, whose plural adds an s, with thousands separated by commas. */
    public static String of(long n, String noun) {
        return of(n, noun, noun + "s");
    }

    /** {@code n} and {@code singular} or {@code plural}, with thousands separated by commas. */
    public static String of(long n, String singular, String plural) {
        return String.format(Locale.ROOT, "%,d %s", n, n == 1 ? singular : plural);
    }
}
