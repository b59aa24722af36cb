package org.starl.platforms.irobotcreate.driver;

import java.util.List;
import java.util.function.Consumer;

/**
 * Finds and checks the Open Interface's stream frames in a byte stream fed in pieces of any
 * size: {@code [19][N][id][data]...[checksum]}, N counting the bytes between itself and the
 * checksum, all bytes of the frame summing to 0 mod 256.
 *
 * <p>A candidate frame starts at a byte 19. It is accepted if its checksum is right and its
 * N bytes parse as whole known packets (and, once {@link #expect} has said which packets the
 * stream carries, are exactly those). A candidate is rejected as soon as the bytes that have
 * arrived rule it out, not only once all N have. Otherwise the decoder resynchronises: it drops the 19
 * and looks for the next one from the byte after it, so a frame that starts inside garbage
 * or inside a damaged frame is still found. Bytes dropped, frames rejected by checksum and
 * frames rejected as malformed are counted. Not thread-safe.
 */
public final class StreamDecoder {
    private static final int MAX_FRAME = 255 + 3;

    private final Consumer<SensorFrame> onFrame;
    private final byte[] buffer = new byte[2 * MAX_FRAME];
    private int length;
    private int expectedN = -1;
    private List<SensorPacket> expected;
    private long frames;
    private long badChecksums;
    private long malformed;
    private long discardedBytes;

    /** A decoder handing every good frame to {@code onFrame}, on the thread that feeds it. */
    public StreamDecoder(Consumer<SensorFrame> onFrame) {
        this.onFrame = onFrame;
    }

    /**
     * Tells the decoder which packets, in which order, the stream carries (what the last
     * Stream command asked for); frames with other contents are rejected. Null accepts any
     * well-formed frame.
     */
    public void expect(List<SensorPacket> packets) {
        this.expected = packets;
        this.expectedN = packets == null ? -1 : packets.size() + OpenInterface.replySize(packets);
    }

    /** Feeds one byte. */
    public void accept(int b) {
        buffer[length++] = (byte) b;
        drain();
    }

    /** Feeds {@code count} bytes of {@code data} from {@code offset}. */
    public void accept(byte[] data, int offset, int count) {
        int at = offset;
        int end = offset + count;
        while (at < end) {
            int chunk = Math.min(end - at, buffer.length - length);
            System.arraycopy(data, at, buffer, length, chunk);
            length += chunk;
            at += chunk;
            drain();
        }
    }

    /** Feeds all of {@code data}. */
    public void accept(byte[] data) {
        accept(data, 0, data.length);
    }

    /** Discards a partial frame, e.g. after pausing the stream to read a reply. */
    public void reset() {
        discardedBytes += length;
        length = 0;
    }

    /** Frames decoded so far. */
    public long frames() {
        return frames;
    }

    /** Candidate frames rejected for a wrong checksum. */
    public long badChecksums() {
        return badChecksums;
    }

    /** Candidate frames with a right checksum rejected for contents that do not parse (or were not expected). */
    public long malformed() {
        return malformed;
    }

    /** Bytes dropped while looking for a frame, the 19s of rejected candidates included. */
    public long discardedBytes() {
        return discardedBytes;
    }

    /** Bytes held back as the start of a frame not yet complete. */
    public int pendingBytes() {
        return length;
    }

    private void drain() {
        int start = 0;
        while (true) {
            while (start < length && (buffer[start] & 0xff) != OpenInterface.STREAM_HEADER) {
                start++;
                discardedBytes++;
            }
            if (length - start < 2) {
                break;
            }
            int n = buffer[start + 1] & 0xff;
            if (n == 0 || (expectedN >= 0 && n != expectedN)) {
                malformed++;
                start++;
                discardedBytes++;
                continue;
            }
            if (length - start < n + 3) {
                if (prefixCannotBeAFrame(start, n)) {
                    malformed++;
                    start++;
                    discardedBytes++;
                    continue;
                }
                break;
            }
            SensorFrame frame = check(start, n);
            if (frame == null) {
                start++;
                discardedBytes++;
                continue;
            }
            start += n + 3;
            frames++;
            onFrame.accept(frame);
        }
        if (start > 0) {
            System.arraycopy(buffer, start, buffer, 0, length - start);
            length -= start;
        }
    }

    /**
     * True if the bytes of an incomplete candidate seen so far already rule it out: an
     * unknown packet id, a packet running past N, or (for a known stream) another packet
     * than expected. So a false header with a long N does not hold back the frames behind it.
     */
    private boolean prefixCannotBeAFrame(int start, int n) {
        int at = start + 2;
        int end = start + 2 + n;
        int index = 0;
        while (at < length && at < end) {
            SensorPacket packet = SensorPacket.byId(buffer[at] & 0xff);
            if (packet == null || at + 1 + packet.size() > end) {
                return true;
            }
            if (expected != null && (index >= expected.size() || expected.get(index) != packet)) {
                return true;
            }
            at += 1 + packet.size();
            index++;
        }
        return false;
    }

    private SensorFrame check(int start, int n) {
        int sum = 0;
        for (int i = start; i < start + n + 3; i++) {
            sum += buffer[i] & 0xff;
        }
        if ((sum & 0xff) != 0) {
            badChecksums++;
            return null;
        }
        SensorFrame frame = SensorFrame.parseTagged(buffer, start + 2, n);
        if (frame == null || (expected != null && !frame.packets().equals(expected))) {
            malformed++;
            return null;
        }
        return frame;
    }
}
