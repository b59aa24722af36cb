package org.starl.platforms.fakes.ardrone2;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

/**
 * Reads AT commands the way the drone does (for the fake drone and for tests): a datagram
 * holds commands {@code AT*NAME=seq,args...} each ended by a carriage return; a command that
 * does not parse is skipped and counted, never thrown.
 */
public final class AtParser {

    /** One received command. */
    public record Parsed(String name, long sequence, List<String> arguments) {

        /** Argument {@code index} as an int, or null if missing or not a number. */
        public Integer intArgument(int index) {
            if (index >= arguments.size()) {
                return null;
            }
            try {
                return Integer.parseInt(arguments.get(index));
            } catch (NumberFormatException e) {
                return null;
            }
        }

        /** Argument {@code index} read as the IEEE-754 bits of a float, or null. */
        public Float floatArgument(int index) {
            Integer bits = intArgument(index);
            return bits == null ? null : Float.intBitsToFloat(bits);
        }
    }

    private long malformed;

    /** The commands in the first {@code length} bytes of {@code datagram}, in order. */
    public List<Parsed> parse(byte[] datagram, int length) {
        List<Parsed> commands = new ArrayList<>();
        String text = new String(datagram, 0, Math.max(0, Math.min(length, datagram.length)), StandardCharsets.US_ASCII);
        for (String line : text.split("\r")) {
            if (line.isEmpty()) {
                continue;
            }
            Parsed parsed = parseOne(line);
            if (parsed == null) {
                malformed++;
            } else {
                commands.add(parsed);
            }
        }
        return commands;
    }

    /** Commands that did not parse, so far. */
    public long malformedCount() {
        return malformed;
    }

    private static Parsed parseOne(String line) {
        int equals = line.indexOf('=');
        if (!line.startsWith("AT*") || equals < 4) {
            return null;
        }
        String name = line.substring(3, equals);
        List<String> fields = split(line.substring(equals + 1));
        if (fields == null || fields.isEmpty()) {
            return null;
        }
        long sequence;
        try {
            sequence = Long.parseLong(fields.get(0));
        } catch (NumberFormatException e) {
            return null;
        }
        if (sequence < 1) {
            return null;
        }
        return new Parsed(name, sequence, fields.subList(1, fields.size()));
    }

    /** Splits on commas outside double quotes, dropping the quotes; null if a quote is left open. */
    private static List<String> split(String text) {
        List<String> fields = new ArrayList<>();
        StringBuilder field = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                fields.add(field.toString());
                field.setLength(0);
            } else {
                field.append(c);
            }
        }
        if (quoted) {
            return null;
        }
        fields.add(field.toString());
        return fields;
    }
}
