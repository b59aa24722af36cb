package org.starl.bench;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.MwVariable;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.SwVariable;
import org.starl.runtime.dsm.ValueType;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.SimulatedRadio;
import org.starl.runtime.net.Transport;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

/**
 * A typical shared-memory update end to end on one core: a robot writes its {@code pos[pid]}
 * slot, the update is encoded, framed and tagged (HMAC-SHA256), then authenticated, decoded
 * and merged by a second robot. The two robots share a {@link SimulatedRadio} without delay
 * or loss on a {@link ManualClock}, which the benchmark runs after each write; the radio's own
 * cost (a copy, an event) is part of the figure. Also the bytes on the wire of an Int and of an
 * ItemPosition, as a third endpoint hears them.
 */
public final class SharedMemoryCodecBenchmark implements Benchmark {
    private static final int WARM_UP = 200_000;
    private static final int MEASURED = 1_000_000;

    @Override
    public String name() {
        return "dsm-codec";
    }

    @Override
    public String description() {
        return "shared-memory update: write, encode, HMAC, decode, verify, merge (single core)";
    }

    @Override
    public List<Figure> run() {
        Pair pair = new Pair();
        pair.positions(WARM_UP);
        Stopwatch stopwatch = Stopwatch.start();
        pair.positions(MEASURED);
        double seconds = stopwatch.elapsedSeconds();
        if (!pair.readerPos.get(0).equals(ItemPosition.of(MEASURED + WARM_UP, 1))) {
            throw new IllegalStateException("the reader did not receive the last update");
        }
        List<Figure> figures = new ArrayList<>();
        figures.add(new Figure("ItemPosition update, encode + decode", MEASURED / seconds, "messages/s"));
        figures.add(new Figure("bytes on the wire, update of one ItemPosition", pair.positionBytes(), "bytes"));
        figures.add(new Figure("bytes on the wire, update of one Int", pair.intBytes(), "bytes"));
        return figures;
    }

    /** A writer and a reader on one radio. */
    private static final class Pair {
        final ManualClock clock = new ManualClock();
        final SimulatedRadio radio = new SimulatedRadio(clock, RandomSource.seeded(2));
        final SharedMemory writer;
        final SwVariable<ItemPosition> writerPos;
        final MwVariable<Long> writerIndex;
        final SwVariable<ItemPosition> readerPos;
        private long written;

        Pair() {
            GroupKey key = GroupKey.fromPassphrase("benchmark");
            writer = memory(new Messenger(radio.endpoint(0), new FrameCodec(1, key, 0), 0));
            SharedMemory reader = memory(new Messenger(radio.endpoint(1), new FrameCodec(1, key, 1), 0));
            writerPos = writer.singleWriter("pos", ValueType.POSITION, ItemPosition.ORIGIN);
            writerIndex = writer.multiWriter("sharedIndex", ValueType.INT, 0L);
            readerPos = reader.singleWriter("pos", ValueType.POSITION, ItemPosition.ORIGIN);
            reader.multiWriter("sharedIndex", ValueType.INT, 0L);
        }

        private SharedMemory memory(Messenger messenger) {
            return new SharedMemory(messenger, 2, clock, RandomSource.seeded(messenger.selfId()), TraceSink.NONE,
                    DsmConfig.DEFAULT);
        }

        void positions(int count) {
            for (int i = 0; i < count; i++) {
                written++;
                writerPos.set(0, ItemPosition.of(written, 1));
                writer.publishPending();
                clock.runNext();
            }
        }

        int positionBytes() {
            writerPos.set(0, ItemPosition.of(1234.5, 678.25));
            return publishedBytes();
        }

        int intBytes() {
            writerIndex.set(writerIndex.get() + 1);
            return publishedBytes();
        }

        /** The size of the update now pending, as a listener on the radio receives it. */
        private int publishedBytes() {
            Transport listener = radio.endpoint(2);
            int[] bytes = {-1};
            listener.setReceiver(datagram -> bytes[0] = datagram.length);
            writer.publishPending();
            clock.advanceBy(0);
            listener.close();
            if (bytes[0] < 0) {
                throw new IllegalStateException("the listener heard no update");
            }
            return bytes[0];
        }
    }
}
