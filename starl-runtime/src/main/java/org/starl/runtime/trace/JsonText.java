package org.starl.runtime.trace;

/**
 * The pieces of JSON the trace writes, spelled the same on every JVM: strings escaped per
 * RFC 8259, times from integer microseconds, coordinates rounded to micrometres. (Java's own
 * double printing changed between JDK 17 and 19; a trace must not.)
 */
final class JsonText {
    private JsonText() {
    }

    static void string(StringBuilder out, String text) {
        out.append('"');
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            switch (c) {
                case '"' -> out.append("\\\"");
                case '\\' -> out.append("\\\\");
                case '\n' -> out.append("\\n");
                case '\r' -> out.append("\\r");
                case '\t' -> out.append("\\t");
                default -> {
                    if (c < 0x20 || Character.isSurrogate(c) && !validSurrogateAt(text, i)) {
                        out.append(String.format("\\u%04x", (int) c));
                    } else {
                        out.append(c);
                    }
                }
            }
        }
        out.append('"');
    }

    private static boolean validSurrogateAt(String text, int i) {
        char c = text.charAt(i);
        if (Character.isHighSurrogate(c)) {
            return i + 1 < text.length() && Character.isLowSurrogate(text.charAt(i + 1));
        }
        return i > 0 && Character.isHighSurrogate(text.charAt(i - 1));
    }

    /** Seconds from microseconds, exactly: {@code 12.5}, {@code 0.000001}, {@code 3}. */
    static void seconds(StringBuilder out, long micros) {
        fixed(out, micros, 1_000_000, 6);
    }

    /** A millimetre value rounded to 0.001 mm, trailing zeros dropped; non-finite values as null. */
    static void millimetres(StringBuilder out, double value) {
        if (Double.isNaN(value) || Double.isInfinite(value)) {
            out.append("null");
            return;
        }
        fixed(out, Math.round(value * 1000), 1000, 3);
    }

    /** An angle in radians rounded to 1e-6. */
    static void radians(StringBuilder out, double value) {
        if (Double.isNaN(value) || Double.isInfinite(value)) {
            out.append("null");
            return;
        }
        fixed(out, Math.round(value * 1_000_000), 1_000_000, 6);
    }

    private static void fixed(StringBuilder out, long scaled, long unit, int digits) {
        if (scaled < 0) {
            out.append('-');
            scaled = -scaled;
        }
        out.append(scaled / unit);
        long fraction = scaled % unit;
        if (fraction != 0) {
            StringBuilder tail = new StringBuilder(Long.toString(fraction));
            while (tail.length() < digits) {
                tail.insert(0, '0');
            }
            int end = tail.length();
            while (tail.charAt(end - 1) == '0') {
                end--;
            }
            out.append('.').append(tail, 0, end);
        }
    }
}
