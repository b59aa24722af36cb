package org.starl.runtime.position;

import java.net.InetAddress;
import java.util.Arrays;

/**
 * A block of IP addresses written as a literal: one address ({@code 10.0.0.5}, {@code fe80::1})
 * or a CIDR block ({@code 10.0.0.0/24}, {@code 2001:db8::/32}). Only literals are read, never
 * a host name, so reading a config never waits for DNS. An IPv4 address written in its
 * IPv6-mapped form ({@code ::ffff:10.0.0.5}) is that IPv4 address: a datagram from 10.0.0.5
 * matches whichever way either side writes it.
 */
public final class AddressRange {
    private static final int IPV4_BYTES = 4;
    private static final int IPV6_BYTES = 16;
    private static final int MAPPED_PREFIX_BITS = 96;

    private final byte[] network;
    private final int prefixBits;
    private final String text;

    private AddressRange(byte[] network, int prefixBits, String text) {
        this.network = network;
        this.prefixBits = prefixBits;
        this.text = text;
    }

    /**
     * The range {@code text} writes.
     *
     * @throws IllegalArgumentException naming what is wrong, if {@code text} is not an IPv4 or
     *                                  IPv6 literal with an optional {@code /prefix}
     */
    public static AddressRange parse(String text) {
        if (text == null || text.isEmpty()) {
            throw new IllegalArgumentException("expected an IP address or ADDRESS/PREFIX, found "
                    + (text == null ? "null" : "an empty text"));
        }
        String trimmed = text.trim();
        int slash = trimmed.indexOf('/');
        String address = slash < 0 ? trimmed : trimmed.substring(0, slash);
        byte[] bytes = address.indexOf(':') >= 0 ? ipv6(address, text) : ipv4(address, text);
        int maxBits = bytes.length * 8;
        int prefix = maxBits;
        if (slash >= 0) {
            String digits = trimmed.substring(slash + 1);
            if (!digits.matches("\\d{1,3}")) {
                throw new IllegalArgumentException("'" + text + "': the prefix after / must be a number 0.." + maxBits);
            }
            prefix = Integer.parseInt(digits);
            if (prefix > maxBits) {
                throw new IllegalArgumentException("'" + text + "': the prefix after / must be a number 0.." + maxBits
                        + ", was " + prefix);
            }
        }
        if (bytes.length == IPV6_BYTES && isMapped(bytes) && prefix >= MAPPED_PREFIX_BITS) {
            bytes = Arrays.copyOfRange(bytes, IPV6_BYTES - IPV4_BYTES, IPV6_BYTES);
            prefix -= MAPPED_PREFIX_BITS;
        }
        return new AddressRange(mask(bytes, prefix), prefix, trimmed);
    }

    /** True if {@code address} lies in this range. */
    public boolean contains(InetAddress address) {
        byte[] bytes = address.getAddress();
        if (bytes.length == IPV6_BYTES && isMapped(bytes)) {
            bytes = Arrays.copyOfRange(bytes, IPV6_BYTES - IPV4_BYTES, IPV6_BYTES);
        }
        if (bytes.length != network.length) {
            return false;
        }
        return Arrays.equals(mask(bytes, prefixBits), network);
    }

    /** The range as it was written. */
    @Override
    public String toString() {
        return text;
    }

    private static boolean isMapped(byte[] bytes) {
        for (int i = 0; i < 10; i++) {
            if (bytes[i] != 0) {
                return false;
            }
        }
        return bytes[10] == (byte) 0xFF && bytes[11] == (byte) 0xFF;
    }

    private static byte[] mask(byte[] bytes, int prefixBits) {
        byte[] masked = bytes.clone();
        for (int i = 0; i < masked.length; i++) {
            int keep = Math.max(0, Math.min(8, prefixBits - 8 * i));
            masked[i] = (byte) (masked[i] & (0xFF << (8 - keep)));
        }
        return masked;
    }

    /** A dotted quad: four decimal numbers 0..255. */
    private static byte[] ipv4(String address, String text) {
        if (!address.matches("\\d{1,3}(\\.\\d{1,3}){3}")) {
            throw new IllegalArgumentException("'" + text + "' is not an IP address (IPv4 like 10.0.0.5, IPv6 like "
                    + "fe80::1, either with an optional /prefix; host names are not accepted)");
        }
        String[] parts = address.split("\\.");
        byte[] bytes = new byte[IPV4_BYTES];
        for (int i = 0; i < IPV4_BYTES; i++) {
            int value = Integer.parseInt(parts[i]);
            if (value > 255) {
                throw new IllegalArgumentException("'" + text + "': " + value + " is not a number 0..255");
            }
            bytes[i] = (byte) value;
        }
        return bytes;
    }

    /** Eight groups of up to four hex digits, one run of zero groups written {@code ::}, the last two may be a dotted quad. */
    private static byte[] ipv6(String address, String text) {
        IllegalArgumentException bad = new IllegalArgumentException("'" + text + "' is not an IPv6 address");
        if (address.indexOf('%') >= 0) {
            throw new IllegalArgumentException("'" + text + "': an IPv6 zone (%...) is not accepted");
        }
        int gap = address.indexOf("::");
        if (gap >= 0 && address.indexOf("::", gap + 1) >= 0) {
            throw bad;
        }
        String head = gap < 0 ? address : address.substring(0, gap);
        String tail = gap < 0 ? "" : address.substring(gap + 2);
        int[] headGroups = groups(head, bad);
        int[] tailGroups = groups(tail, bad);
        int total = headGroups.length + tailGroups.length;
        if (gap < 0 ? total != 8 : total > 7) {
            throw bad;
        }
        byte[] bytes = new byte[IPV6_BYTES];
        for (int i = 0; i < headGroups.length; i++) {
            bytes[2 * i] = (byte) (headGroups[i] >> 8);
            bytes[2 * i + 1] = (byte) headGroups[i];
        }
        for (int i = 0; i < tailGroups.length; i++) {
            int at = 8 - tailGroups.length + i;
            bytes[2 * at] = (byte) (tailGroups[i] >> 8);
            bytes[2 * at + 1] = (byte) tailGroups[i];
        }
        return bytes;
    }

    /** The 16-bit groups of one side of {@code ::}; a trailing dotted quad counts as two groups. */
    private static int[] groups(String side, IllegalArgumentException bad) {
        if (side.isEmpty()) {
            return new int[0];
        }
        String[] parts = side.split(":", -1);
        boolean quad = parts[parts.length - 1].indexOf('.') >= 0;
        int[] groups = new int[parts.length + (quad ? 1 : 0)];
        for (int i = 0; i < parts.length; i++) {
            String part = parts[i];
            if (quad && i == parts.length - 1) {
                byte[] v4 = ipv4(part, side);
                groups[i] = ((v4[0] & 0xFF) << 8) | (v4[1] & 0xFF);
                groups[i + 1] = ((v4[2] & 0xFF) << 8) | (v4[3] & 0xFF);
            } else if (part.matches("[0-9a-fA-F]{1,4}")) {
                groups[i] = Integer.parseInt(part, 16);
            } else {
                throw bad;
            }
        }
        return groups;
    }
}
