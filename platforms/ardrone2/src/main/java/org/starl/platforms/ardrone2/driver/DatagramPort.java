package org.starl.platforms.ardrone2.driver;

import java.io.Closeable;
import java.io.IOException;

/**
 * One end of a UDP conversation, small enough to fake: sends to its peer, and hands over
 * received datagrams without blocking, so that a driver can poll it from its clock's tasks.
 */
public interface DatagramPort extends Closeable {

    /** Sends {@code length} bytes of {@code data} to the peer; does nothing if no peer is known yet. */
    void send(byte[] data, int length) throws IOException;

    /** Copies one waiting datagram into {@code buffer} and returns its length, or -1 if none is waiting. */
    int poll(byte[] buffer) throws IOException;

    /** The local port this end is bound to. */
    int localPort();

    @Override
    void close();
}
