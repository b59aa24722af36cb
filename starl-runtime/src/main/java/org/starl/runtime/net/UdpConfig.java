package org.starl.runtime.net;

import java.net.InetSocketAddress;
import java.net.NetworkInterface;
import java.util.Collections;
import java.util.Map;
import java.util.Objects;
import java.util.SortedMap;
import java.util.TreeMap;

/**
 * How a {@link UdpTransport} reaches its group: either unicast to a list of participant
 * addresses, or one multicast group.
 *
 * <p>The wire format has no destination field, so in multicast mode a
 * {@link Transport#send(int, byte[]) send} to one peer still goes unicast, to the peer's
 * address in {@code participants}; a peer without an address there is unreachable (sends to
 * it are dropped and counted) rather than told, through the group, what was meant for another.
 *
 * @param selfId               this robot's participant id, 0..65535
 * @param bindAddress          local address and port to bind; port 0 picks a free one. For multicast, the
 *                             wildcard address and the group's port (the socket also sends, so not the group address)
 * @param participants         every participant's address, self included, in id order; may be empty at first (see {@link UdpTransport#setParticipants})
 * @param multicastGroup       the group address and port to join and broadcast to, or null for unicast
 * @param multicastInterface   the interface to join and send the group on, or null for the system's default
 * @param maxDatagramBytes     largest datagram sent or received; larger ones are dropped and counted
 * @param receiveQueueCapacity datagrams received but not yet run on the clock; more are dropped
 * @param sendQueueCapacity    datagrams waiting for the sender thread; more are dropped
 */
public record UdpConfig(int selfId, InetSocketAddress bindAddress, SortedMap<Integer, InetSocketAddress> participants,
                        InetSocketAddress multicastGroup, NetworkInterface multicastInterface,
                        int maxDatagramBytes, int receiveQueueCapacity, int sendQueueCapacity) {

    /** Capacity of each queue unless told otherwise: a few program-loop periods of traffic. */
    public static final int DEFAULT_QUEUE_CAPACITY = 256;
    /** The largest payload a UDP datagram over IPv4 can carry. */
    public static final int MAX_UDP_PAYLOAD_BYTES = 65_507;

    /** Checks the fields and makes {@code participants} an unmodifiable sorted copy. */
    public UdpConfig {
        if (selfId < 0 || selfId > FrameCodec.MAX_PARTICIPANT_ID) {
            throw new IllegalArgumentException("selfId must be in 0.." + FrameCodec.MAX_PARTICIPANT_ID + ", was " + selfId);
        }
        Objects.requireNonNull(bindAddress, "bindAddress");
        if (!bindAddress.isUnresolved() && bindAddress.getAddress().isMulticastAddress()) {
            // The one socket also sends, and a datagram cannot come from a multicast address.
            throw new IllegalArgumentException("bind to the wildcard or a unicast address, not the group " + bindAddress);
        }
        participants = sortedCopy(participants);
        if (multicastGroup != null && (multicastGroup.isUnresolved() || !multicastGroup.getAddress().isMulticastAddress())) {
            throw new IllegalArgumentException(multicastGroup + " is not a multicast group address");
        }
        if (multicastGroup == null && multicastInterface != null) {
            throw new IllegalArgumentException("a multicast interface needs a multicast group");
        }
        if (maxDatagramBytes < 1 || maxDatagramBytes > MAX_UDP_PAYLOAD_BYTES) {
            throw new IllegalArgumentException(
                    "maxDatagramBytes must be in 1.." + MAX_UDP_PAYLOAD_BYTES + ", was " + maxDatagramBytes);
        }
        if (receiveQueueCapacity < 1 || sendQueueCapacity < 1) {
            throw new IllegalArgumentException("queue capacities must be positive, were "
                    + receiveQueueCapacity + " and " + sendQueueCapacity);
        }
    }

    /** Unicast to each of {@code participants}, with default sizes. */
    public static UdpConfig unicast(int selfId, InetSocketAddress bindAddress,
                                    Map<Integer, InetSocketAddress> participants) {
        return new UdpConfig(selfId, bindAddress, sortedCopy(participants), null, null,
                FrameCodec.MAX_DATAGRAM_BYTES, DEFAULT_QUEUE_CAPACITY, DEFAULT_QUEUE_CAPACITY);
    }

    /** Broadcasts to {@code group} on the default interface, with no unicast peers and default sizes. */
    public static UdpConfig multicast(int selfId, InetSocketAddress bindAddress, InetSocketAddress group) {
        return new UdpConfig(selfId, bindAddress, new TreeMap<>(), Objects.requireNonNull(group, "group"), null,
                FrameCodec.MAX_DATAGRAM_BYTES, DEFAULT_QUEUE_CAPACITY, DEFAULT_QUEUE_CAPACITY);
    }

    /** True if broadcasts go to a multicast group. */
    public boolean isMulticast() {
        return multicastGroup != null;
    }

    /** This configuration with other participant addresses. */
    public UdpConfig withParticipants(Map<Integer, InetSocketAddress> newParticipants) {
        return new UdpConfig(selfId, bindAddress, sortedCopy(newParticipants), multicastGroup, multicastInterface,
                maxDatagramBytes, receiveQueueCapacity, sendQueueCapacity);
    }

    /** This configuration joining the multicast group on {@code networkInterface}. */
    public UdpConfig withMulticastInterface(NetworkInterface networkInterface) {
        return new UdpConfig(selfId, bindAddress, participants, multicastGroup, networkInterface,
                maxDatagramBytes, receiveQueueCapacity, sendQueueCapacity);
    }

    /** This configuration with another datagram size limit. */
    public UdpConfig withMaxDatagramBytes(int bytes) {
        return new UdpConfig(selfId, bindAddress, participants, multicastGroup, multicastInterface,
                bytes, receiveQueueCapacity, sendQueueCapacity);
    }

    /** This configuration with other queue capacities. */
    public UdpConfig withQueueCapacities(int receiveCapacity, int sendCapacity) {
        return new UdpConfig(selfId, bindAddress, participants, multicastGroup, multicastInterface,
                maxDatagramBytes, receiveCapacity, sendCapacity);
    }

    static SortedMap<Integer, InetSocketAddress> sortedCopy(Map<Integer, InetSocketAddress> participants) {
        Objects.requireNonNull(participants, "participants");
        TreeMap<Integer, InetSocketAddress> copy = new TreeMap<>();
        for (Map.Entry<Integer, InetSocketAddress> entry : participants.entrySet()) {
            copy.put(Objects.requireNonNull(entry.getKey(), "participant id"),
                    Objects.requireNonNull(entry.getValue(), "address of participant " + entry.getKey()));
        }
        return Collections.unmodifiableSortedMap(copy);
    }
}
