package org.starl.platforms.ardrone2.driver;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

/**
 * Numbers AT commands and packs them into datagrams. Sequence numbers start at 1 (which also
 * tells the drone to reset its count) and increase by one a command; the drone ignores a
 * command whose number is not above the last it took. A datagram holds as many whole
 * commands as fit in {@link #MAX_DATAGRAM_BYTES}.
 */
public final class AtSequencer {
    /** The drone reads at most this many bytes of a datagram. */
    public static final int MAX_DATAGRAM_BYTES = 1024;

    private long next = 1;

    /** The sequence number the next command will get. */
    public long nextSequence() {
        return next;
    }

    /** Numbers {@code commands} in order and packs them into as few datagrams as fit. */
    public List<byte[]> pack(List<AtCommand> commands) {
        List<byte[]> datagrams = new ArrayList<>();
        ByteArrayOutputStream current = new ByteArrayOutputStream();
        for (AtCommand command : commands) {
            byte[] bytes = command.encode(next).getBytes(StandardCharsets.US_ASCII);
            if (bytes.length > MAX_DATAGRAM_BYTES) {
                throw new IllegalArgumentException("an AT command longer than a datagram: " + command.name());
            }
            next++;
            if (current.size() + bytes.length > MAX_DATAGRAM_BYTES) {
                datagrams.add(current.toByteArray());
                current.reset();
            }
            current.write(bytes, 0, bytes.length);
        }
        if (current.size() > 0) {
            datagrams.add(current.toByteArray());
        }
        return datagrams;
    }
}
