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
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

/**
 * A typical shared-memory update end to end on one core: a robot writes its {@code pos[pid]}
 * slot, the update is encoded, framed and tagged (HMAC-SHA256), then authenticated, decoded
 * and merged by a second robot. Also the bytes on the wire of an Int and of an ItemPosition.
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

    /** A writer and a reader joined by a direct link. */
    private static final class Pair {
        final ManualClock clock = new ManualClock();
        final DirectLink link = new DirectLink();
        final SharedMemory writer;
        final SwVariable<ItemPosition> writerPos;
        final MwVariable<Long> writerIndex;
        final SwVariable<ItemPosition> readerPos;
        private long written;

        Pair() {
            GroupKey key = GroupKey.fromPassphrase("benchmark");
            writer = memory(new Messenger(link.first(), new FrameCodec(1, key, 0), 0));
            SharedMemory reader = memory(new Messenger(link.second(), new FrameCodec(1, key, 1), 0));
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
            }
        }

        int positionBytes() {
            writerPos.set(0, ItemPosition.of(1234.5, 678.25));
            writer.publishPending();
            return link.lastDatagramBytes();
        }

        int intBytes() {
            writerIndex.set(writerIndex.get() + 1);
            writer.publishPending();
            return link.lastDatagramBytes();
        }
    }
}
