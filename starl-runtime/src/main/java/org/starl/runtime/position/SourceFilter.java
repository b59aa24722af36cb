package org.starl.runtime.position;

import java.net.InetAddress;
import java.util.List;
import org.starl.runtime.util.Lists;

/**
 * Which senders the position feed believes: the localisation server's addresses. A datagram
 * from any other address is dropped unread, so a machine on the robots' network cannot
 * steer a robot by sending it fixes. {@link #ANY} believes every sender.
 */
public final class SourceFilter {
    /** Believes every sender (no {@code positions.sources} given). */
    public static final SourceFilter ANY = new SourceFilter(null);

    /** The ranges believed, or null for any. */
    private final List<AddressRange> ranges;

    private SourceFilter(List<AddressRange> ranges) {
        this.ranges = ranges;
    }

    /**
     * Believes the senders in {@code ranges} only.
     *
     * @throws IllegalArgumentException if {@code ranges} is empty: a feed that believes nobody
     *                                  would hold the robot for ever
     */
    public static SourceFilter of(List<AddressRange> ranges) {
        if (ranges.isEmpty()) {
            throw new IllegalArgumentException("name at least one address or range (leave it out to accept any sender)");
        }
        return new SourceFilter(Lists.copyOf(ranges));
    }

    /** True if a datagram from {@code sender} is believed. */
    public boolean accepts(InetAddress sender) {
        if (ranges == null) {
            return true;
        }
        for (AddressRange range : ranges) {
            if (range.contains(sender)) {
                return true;
            }
        }
        return false;
    }

    /** True if every sender is believed. */
    public boolean acceptsAny() {
        return ranges == null;
    }

    /** The ranges believed, in the order given (empty for {@link #ANY}). */
    public List<AddressRange> ranges() {
        return ranges == null ? Lists.<AddressRange>of() : ranges;
    }

    @Override
    public String toString() {
        return ranges == null ? "any sender" : ranges.toString();
    }
}
