package org.starl.runtime.position;

import java.net.InetAddress;
import java.net.UnknownHostException;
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

    /** A dotted quad: four decimal numbers 0..255 (checked here, so the JDK never mistakes it for a host name). */
    private static byte[] ipv4(String address, String text) {
        if (!address.matches("\\d{1,3}(\\.\\d{1,3}){3}")) {
            throw new IllegalArgumentException("'" + text + "' is not an IP address (IPv4 like 10.0.0.5, IPv6 like "
                    + "fe80::1, either with an optional /prefix; host names are not accepted)");
        }
        for (String part : address.split("\\.")) {
            if (Integer.parseInt(part) > 255) {
                throw new IllegalArgumentException("'" + text + "': " + part + " is not a number 0..255");
            }
        }
        return literal(address, text);
    }

    /**
     * An IPv6 literal, read by the JDK: a text with a colon is always parsed as an address,
     * never looked up, so only hex digits, colons and a trailing dotted quad are let through.
     */
    private static byte[] ipv6(String address, String text) {
        if (address.indexOf('%') >= 0) {
            throw new IllegalArgumentException("'" + text + "': an IPv6 zone (%...) is not accepted");
        }
        if (!address.matches("[0-9a-fA-F:]*(\\d{1,3}(\\.\\d{1,3}){3})?")) {
            throw new IllegalArgumentException("'" + text + "' is not an IPv6 address");
        }
        byte[] bytes = literal(address, text);
        if (bytes.length == IPV4_BYTES) {
            // The JDK reads ::ffff:a.b.c.d as the IPv4 address; keep the 16 bytes that were written.
            byte[] mapped = new byte[IPV6_BYTES];
            mapped[10] = (byte) 0xFF;
            mapped[11] = (byte) 0xFF;
            System.arraycopy(bytes, 0, mapped, 12, IPV4_BYTES);
            return mapped;
        }
        return bytes;
    }

    private static byte[] literal(String address, String text) {
        try {
            return InetAddress.getByName(address).getAddress();
        } catch (UnknownHostException e) {
            throw new IllegalArgumentException("'" + text + "' is not an " + (address.indexOf(':') >= 0 ? "IPv6" : "IP")
                    + " address");
        }
    }
}
