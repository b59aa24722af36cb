package org.starl.platforms.ardrone2.driver;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.SocketAddress;
import java.nio.ByteBuffer;
import java.nio.channels.DatagramChannel;

/**
 * A {@link DatagramPort} over a non-blocking {@link DatagramChannel}. Either it sends to a
 * fixed peer (the driver: the drone's 5556 and 5554), or it answers whoever last sent to it
 * (the fake drone, as the real one answers the client that woke its navdata).
 */
public final class UdpDatagramPort implements DatagramPort {
    private final DatagramChannel channel;
    private final boolean learnsPeer;
    private volatile SocketAddress peer;

    private UdpDatagramPort(DatagramChannel channel, SocketAddress peer, boolean learnsPeer) {
        this.channel = channel;
        this.peer = peer;
        this.learnsPeer = learnsPeer;
    }

    /** Binds {@code local} (port 0 for any) and sends to {@code peer}. */
    public static UdpDatagramPort to(InetSocketAddress local, InetSocketAddress peer) throws IOException {
        return new UdpDatagramPort(open(local), peer, false);
    }

    /** Binds {@code local} and answers whoever sent the latest datagram. */
    public static UdpDatagramPort answering(InetSocketAddress local) throws IOException {
        return new UdpDatagramPort(open(local), null, true);
    }

    private static DatagramChannel open(InetSocketAddress local) throws IOException {
        DatagramChannel channel = DatagramChannel.open();
        try {
            channel.socket().setReuseAddress(true);
            channel.socket().bind(local);
            channel.configureBlocking(false);
            return channel;
        } catch (IOException | RuntimeException e) {
            channel.close();
            throw e;
        }
    }

    @Override
    public void send(byte[] data, int length) throws IOException {
        SocketAddress to = peer;
        if (to != null) {
            channel.send(ByteBuffer.wrap(data, 0, length), to);
        }
    }

    @Override
    public int poll(byte[] buffer) throws IOException {
        ByteBuffer target = ByteBuffer.wrap(buffer);
        SocketAddress from = channel.receive(target);
        if (from == null) {
            return -1;
        }
        if (learnsPeer) {
            peer = from;
        }
        return target.position();
    }

    @Override
    public int localPort() {
        return channel.socket().getLocalPort();
    }

    @Override
    public void close() {
        try {
            channel.close();
        } catch (IOException e) {
            // Closing is best effort: the channel is unusable either way.
        }
    }
}
