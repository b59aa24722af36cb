package org.starl.platforms.ardrone2.driver;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.SocketAddress;
import java.nio.ByteBuffer;
import java.nio.channels.DatagramChannel;

/**
 * A {@link DatagramPort} over a non-blocking {@link DatagramChannel} that sends to a fixed
 * peer: the driver's end, towards the drone's 5556 and 5554.
 */
public final class UdpDatagramPort implements DatagramPort {
    private final DatagramChannel channel;
    private final SocketAddress peer;

    private UdpDatagramPort(DatagramChannel channel, SocketAddress peer) {
        this.channel = channel;
        this.peer = peer;
    }

    /** Binds {@code local} (port 0 for any) and sends to {@code peer}. */
    public static UdpDatagramPort to(InetSocketAddress local, InetSocketAddress peer) throws IOException {
        return new UdpDatagramPort(open(local), peer);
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
        channel.send(ByteBuffer.wrap(data, 0, length), peer);
    }

    @Override
    public int poll(byte[] buffer) throws IOException {
        ByteBuffer target = ByteBuffer.wrap(buffer);
        SocketAddress from = channel.receive(target);
        if (from == null) {
            return -1;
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
