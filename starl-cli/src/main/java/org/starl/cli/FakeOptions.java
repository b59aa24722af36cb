package org.starl.cli;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.Pose;

/**
 * The options the fakes share, read into values: where the robot starts, where its position
 * feed goes, how often it reports. A bad value is a usage error naming the option.
 */
final class FakeOptions {
    private FakeOptions() {
    }

    /** {@code X,Y,HEADING}: mm, mm, degrees counter-clockwise from +x; {@code X,Y,Z,HEADING} for a drone in the air. */
    static Pose start(String text, boolean mayHaveZ) {
        String[] parts = text.split(",", -1);
        String form = mayHaveZ ? "X,Y,HEADING or X,Y,Z,HEADING (mm and degrees)" : "X,Y,HEADING (mm and degrees)";
        if (parts.length != 3 && !(mayHaveZ && parts.length == 4)) {
            throw usage("--start: expected " + form + ", found " + text);
        }
        double[] values = new double[parts.length];
        for (int i = 0; i < parts.length; i++) {
            try {
                values[i] = Double.parseDouble(parts[i].trim());
            } catch (NumberFormatException e) {
                throw usage("--start: expected " + form + ", found " + text);
            }
            if (!Double.isFinite(values[i]) || Math.abs(values[i]) > 1e9) {
                throw usage("--start: expected numbers within ±10⁹, found " + text);
            }
        }
        double z = parts.length == 4 ? values[2] : 0;
        return Pose.of(values[0], values[1], z, Math.toRadians(values[parts.length - 1]));
    }

    /** {@code PORT} (on 127.0.0.1) or {@code HOST:PORT}: where {@code starl run} listens for its position feed. */
    static InetSocketAddress feed(String text) {
        int colon = text.lastIndexOf(':');
        String host = colon < 0 ? null : text.substring(0, colon);
        String digits = colon < 0 ? text : text.substring(colon + 1);
        int port = port("--feed", digits, false);
        if (host == null) {
            return new InetSocketAddress(InetAddress.getLoopbackAddress(), port);
        }
        try {
            return new InetSocketAddress(InetAddress.getByName(strip(host)), port);
        } catch (UnknownHostException e) {
            throw usage("--feed: unknown host " + host);
        }
    }

    /** {@code 127.0.0.1:9001, 127.0.0.1:9002}. */
    static String addresses(List<InetSocketAddress> addresses) {
        List<String> texts = new ArrayList<>();
        for (InetSocketAddress address : addresses) {
            texts.add(address.getAddress().getHostAddress() + ":" + address.getPort());
        }
        return String.join(", ", texts);
    }

    /** A port in 1..65535 (or 0 for any free one, if {@code mayBeAny}). */
    static int port(String option, String digits, boolean mayBeAny) {
        int low = mayBeAny ? 0 : 1;
        try {
            int port = Integer.parseInt(digits.trim());
            if (port >= low && port <= 65535) {
                return port;
            }
        } catch (NumberFormatException e) {
            // Said below.
        }
        throw usage(option + ": expected a port " + low + "..65535, found " + digits);
    }

    /** Report every {@code seconds}, 0.1 to 3600. */
    static long everyMicros(double seconds) {
        if (!(seconds >= 0.1 && seconds <= 3600)) {
            throw usage("--every: expected seconds in 0.1..3600, was " + seconds);
        }
        return Math.round(seconds * 1e6);
    }

    /** A name the feed can carry: one word. */
    static String feedName(String name) {
        if (name.isEmpty() || !name.matches("\\S+")) {
            throw usage("--name: the feed's name of the robot is one word, was '" + name + "'");
        }
        return name;
    }

    private static String strip(String host) {
        return host.startsWith("[") && host.endsWith("]") ? host.substring(1, host.length() - 1) : host;
    }

    static BadOption usage(String message) {
        return new BadOption(message);
    }

    /** An option's value that cannot be used: a usage error, its message naming the option. */
    static final class BadOption extends CommandException {
        private static final long serialVersionUID = 1L;

        BadOption(String message) {
            super(message);
        }

        @Override
        int exitCode() {
            return StarlCommand.EXIT_USAGE;
        }
    }
}
