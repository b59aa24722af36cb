package org.starl.platforms.fakes.ardrone2;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.net.SocketAddress;
import java.nio.ByteBuffer;
import java.nio.channels.DatagramChannel;
import org.starl.platforms.ardrone2.driver.DatagramPort;

/**
 * The drone's end of a UDP conversation: bound to its port, it answers whoever sent the latest
 * datagram, as the real drone sends navdata to the client that woke it. Non-blocking, so the
 * fake polls it from its clock's tasks. The port is bound exclusively (no address reuse): a
 * port another program holds is refused at once, not shared with it.
 */
final class AnsweringUdpPort implements DatagramPort {
    private final DatagramChannel channel;
    private volatile SocketAddress peer;

    private AnsweringUdpPort(DatagramChannel channel) {
        this.channel = channel;
    }

    /**
     * Binds {@code local} (port 0 for any free one).
     *
     * @throws java.net.BindException if the port is taken
     */
    static AnsweringUdpPort bind(InetSocketAddress local) throws IOException {
        DatagramChannel channel = DatagramChannel.open();
        try {
            channel.bind(local);
            channel.configureBlocking(false);
            return new AnsweringUdpPort(channel);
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
        peer = from;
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
