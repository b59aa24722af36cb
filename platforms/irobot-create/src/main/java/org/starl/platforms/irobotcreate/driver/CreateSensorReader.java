package org.starl.platforms.irobotcreate.driver;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.util.Lists;

/**
 * What a real (or fake) Create reports: asks for sensor packets (a stream, or one query) over
 * the {@link OiCommandPort} and decodes what arrives on an {@link InputStream}.
 *
 * <p>Incoming bytes are stream frames (after {@link #stream}) or replies to
 * {@link #query} (while no stream runs). They reach the reader through {@link #pump()}
 * (whatever is available, on the caller's thread), through a reader thread of its own
 * ({@link #startReader}) or through {@link #feed} from elsewhere; each decoded frame updates
 * the odometry (packets 19 and 20) and the latest values, then goes to the listeners, on
 * the thread that delivered the bytes. Reading may happen on another thread than writing.
 */
public final class CreateSensorReader implements AutoCloseable {

    /** What the stream decoder has seen. */
    public record DecoderStats(long frames, long badChecksums, long malformed, long discardedBytes) {
    }

    private record PendingReply(List<SensorPacket> packets, CompletableFuture<SensorFrame> result) {
    }

    private final InputStream in;
    private final OiCommandPort commands;
    private final Object readLock = new Object();
    private final StreamDecoder decoder;
    private final Odometry odometry = new Odometry(Pose.of(0, 0, 0, 0));
    private final ArrayDeque<PendingReply> replies = new ArrayDeque<>();
    private final List<Consumer<SensorFrame>> listeners = new CopyOnWriteArrayList<>();
    private final List<Runnable> deliveries = new ArrayList<>();
    private final byte[] readBuffer = new byte[1024];
    private byte[] replyBytes;
    private int replyFill;
    private SensorFrame latest;
    private List<SensorPacket> streamed = Lists.of();
    private volatile boolean streamPaused;
    private volatile boolean closed;
    private volatile IOException readError;
    private volatile Thread reader;

    /** A reader of what arrives on {@code in}, asking for it through {@code commands}. */
    public CreateSensorReader(InputStream in, OiCommandPort commands) {
        this.in = in;
        this.commands = commands;
        this.decoder = new StreamDecoder(this::onFrame);
    }

    // ---- asking -------------------------------------------------------------------------

    /** Asks for a stream of {@code packets}, a frame every 15 ms; an empty list stops it. */
    public void stream(List<SensorPacket> packets) {
        List<SensorPacket> copy = Lists.copyOf(packets);
        synchronized (readLock) {
            streamed = copy;
            streamPaused = false;
            decoder.expect(copy.isEmpty() ? null : copy);
        }
        commands.write(OpenInterface.stream(copy));
    }

    /** Pauses the stream; it resumes with {@link #resumeStream()}. */
    public void pauseStream() {
        streamPaused = true;
        commands.write(OpenInterface.pauseResumeStream(false));
    }

    /** Resumes a paused stream. */
    public void resumeStream() {
        synchronized (readLock) {
            decoder.reset();
            streamPaused = false;
        }
        commands.write(OpenInterface.pauseResumeStream(true));
    }

    /** The packets the stream carries (empty when none was asked for). */
    public List<SensorPacket> streamedPackets() {
        synchronized (readLock) {
            return streamed;
        }
    }

    /**
     * Asks for {@code packets} once (Sensors for one, Query List for more); the future
     * completes with their values when the reply has arrived, and distance and angle in it
     * count towards the odometry. Replies are not framed, so no stream may be running:
     * stop or pause it first and let the last frame arrive.
     *
     * @throws IllegalStateException if a stream is running
     */
    public CompletableFuture<SensorFrame> query(List<SensorPacket> packets) {
        List<SensorPacket> copy = Lists.copyOf(packets);
        if (copy.isEmpty()) {
            throw new IllegalArgumentException("query at least one packet");
        }
        CompletableFuture<SensorFrame> result = new CompletableFuture<>();
        synchronized (readLock) {
            if (!streamed.isEmpty() && !streamPaused) {
                throw new IllegalStateException("a stream is running; pause or stop it before querying");
            }
            replies.addLast(new PendingReply(copy, result));
        }
        commands.write(copy.size() == 1 ? OpenInterface.sensors(copy.get(0)) : OpenInterface.queryList(copy));
        return result;
    }

    // ---- what was reported --------------------------------------------------------------

    /** Calls {@code listener} with every frame decoded from the stream (not with query replies). */
    public void addListener(Consumer<SensorFrame> listener) {
        listeners.add(listener);
    }

    /** The pose reckoned from the distance and angle reported so far (starting at the origin facing +x). */
    public Pose odometry() {
        synchronized (readLock) {
            return odometry.pose();
        }
    }

    /** Restarts the odometry from {@code pose}. */
    public void resetOdometry(Pose pose) {
        synchronized (readLock) {
            odometry.reset(pose);
        }
    }

    /** The last stream frame decoded, or null before the first. */
    public SensorFrame latest() {
        synchronized (readLock) {
            return latest;
        }
    }

    /** The stream decoder's counts. */
    public DecoderStats decoderStats() {
        synchronized (readLock) {
            return new DecoderStats(decoder.frames(), decoder.badChecksums(), decoder.malformed(),
                    decoder.discardedBytes());
        }
    }

    // ---- reading ------------------------------------------------------------------------

    /**
     * Reads and decodes whatever the input stream has available, without blocking.
     *
     * @return the number of bytes read
     */
    public int pump() throws IOException {
        int total = 0;
        int available = in.available();
        while (available > 0) {
            int n = in.read(readBuffer, 0, Math.min(available, readBuffer.length));
            if (n <= 0) {
                break;
            }
            feed(readBuffer, 0, n);
            total += n;
            available = in.available();
        }
        return total;
    }

    /**
     * Reads on a daemon thread of its own until the stream ends, fails or the reader is
     * closed; a failure is kept for {@link #readError()}.
     */
    public void startReader(String threadName) {
        synchronized (readLock) {
            if (reader != null) {
                throw new IllegalStateException("the reader is already running");
            }
            reader = new Thread(this::readLoop, threadName);
            reader.setDaemon(true);
            reader.start();
        }
    }

    /** Why the reader thread stopped, or null if it did not fail. */
    public IOException readError() {
        return readError;
    }

    private void readLoop() {
        byte[] buffer = new byte[1024];
        try {
            while (!closed) {
                int n = in.read(buffer);
                if (n < 0) {
                    break;
                }
                feed(buffer, 0, n);
            }
        } catch (IOException e) {
            if (!closed) {
                readError = e;
            }
        }
    }

    /** Hands {@code count} received bytes to the reader: for links that deliver bytes by callback. */
    public void feed(byte[] data, int offset, int count) {
        List<Runnable> ready;
        synchronized (readLock) {
            int at = offset;
            int end = offset + count;
            while (at < end) {
                PendingReply reply = replies.peekFirst();
                if (reply == null) {
                    decoder.accept(data, at, end - at);
                    break;
                }
                at = fillReply(reply, data, at, end);
            }
            ready = new ArrayList<>(deliveries);
            deliveries.clear();
        }
        for (Runnable delivery : ready) {
            delivery.run();
        }
    }

    private int fillReply(PendingReply reply, byte[] data, int at, int end) {
        int size = OpenInterface.replySize(reply.packets());
        if (replyBytes == null) {
            replyBytes = new byte[size];
            replyFill = 0;
        }
        int take = Math.min(size - replyFill, end - at);
        System.arraycopy(data, at, replyBytes, replyFill, take);
        replyFill += take;
        if (replyFill == size) {
            SensorFrame frame = SensorFrame.parseReply(reply.packets(), replyBytes, 0);
            replies.pollFirst();
            replyBytes = null;
            reckon(frame);
            deliveries.add(() -> reply.result().complete(frame));
        }
        return at + take;
    }

    /** Called by the decoder, under the read lock. */
    private void onFrame(SensorFrame frame) {
        latest = frame;
        reckon(frame);
        deliveries.add(() -> {
            for (Consumer<SensorFrame> listener : listeners) {
                listener.accept(frame);
            }
        });
    }

    private void reckon(SensorFrame frame) {
        if (frame.has(SensorPacket.DISTANCE) || frame.has(SensorPacket.ANGLE)) {
            odometry.update(frame.valueOr(SensorPacket.DISTANCE, 0),
                    Math.toRadians(frame.valueOr(SensorPacket.ANGLE, 0)));
        }
    }

    /**
     * Closes the input stream and ends the reader thread; replies still awaited complete
     * exceptionally. The command port is not closed: it belongs to whoever made it.
     */
    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        try {
            in.close();
        } catch (IOException e) {
            // Closing anyway.
        }
        List<PendingReply> abandoned;
        synchronized (readLock) {
            abandoned = new ArrayList<>(replies);
            replies.clear();
        }
        for (PendingReply reply : abandoned) {
            reply.result().completeExceptionally(new IOException("the driver was closed"));
        }
        Thread thread = reader;
        if (thread != null && thread != Thread.currentThread()) {
            try {
                thread.join(1000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }
}
