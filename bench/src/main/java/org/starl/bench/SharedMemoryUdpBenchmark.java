package org.starl.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLongArray;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.MwVariable;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.dsm.ValueType;
import org.starl.runtime.net.FrameCodec;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.Messenger;
import org.starl.runtime.net.UdpConfig;
import org.starl.runtime.net.UdpTransport;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;

/**
 * Write-to-visible latency over real UDP on 127.0.0.1: ten robots, each with its own clock
 * thread, socket and shared memory; robot 0 writes a {@code sharedmw} Int every few
 * milliseconds, and every other robot notes when the value shows up in its replica.
 */
public final class SharedMemoryUdpBenchmark implements Benchmark {
    private static final int ROBOTS = 10;
    private static final int WRITES = 600;
    private static final int WARM_UP_WRITES = 100;
    private static final long WRITE_PERIOD_MICROS = 5_000;

    @Override
    public String name() {
        return "dsm-udp";
    }

    @Override
    public String description() {
        return "sharedmw write-to-visible latency, 10 robots on loopback UDP";
    }

    @Override
    public List<Figure> run() {
        // Written on the writer's clock thread, read on the receivers': atomic for visibility.
        AtomicLongArray sentAtNanos = new AtomicLongArray(WRITES + 1);
        ConcurrentLinkedQueue<Long> latenciesNanos = new ConcurrentLinkedQueue<>();
        List<WallClock> clocks = new ArrayList<>();
        List<UdpTransport> transports = new ArrayList<>();
        try {
            List<MwVariable<Long>> variables = new ArrayList<>();
            List<SharedMemory> memories = new ArrayList<>();
            Map<Integer, InetSocketAddress> addresses = new TreeMap<>();
            GroupKey key = GroupKey.fromPassphrase("latency benchmark");
            for (int id = 0; id < ROBOTS; id++) {
                WallClock clock = new WallClock("bench-robot-" + id, e -> { });
                clocks.add(clock);
                UdpTransport transport = UdpTransport.open(UdpConfig.unicast(id,
                        new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), Map.of()), clock);
                transports.add(transport);
                addresses.put(id, transport.localAddress());
                TraceSink arrivals = new TraceSink() {
                    @Override
                    public void shared(long timeMicros, String name, int owner, Object value) {
                        long k = (Long) value;
                        if (k > WARM_UP_WRITES && k <= WRITES) {
                            latenciesNanos.add(WallClock.monotonicNanos() - sentAtNanos.get((int) k));
                        }
                    }
                };
                int robot = id;
                onClock(clock, () -> {
                    Messenger messenger = new Messenger(transport, new FrameCodec(5, key, robot), 0);
                    SharedMemory memory = new SharedMemory(messenger, ROBOTS, clock, RandomSource.seeded(robot),
                            robot == 0 ? TraceSink.NONE : arrivals, DsmConfig.DEFAULT);
                    variables.add(memory.multiWriter("value", ValueType.INT, 0L));
                    memories.add(memory);
                    memory.start();
                });
            }
            transports.forEach(t -> t.setParticipants(addresses));
            WallClock writerClock = clocks.get(0);
            for (int k = 1; k <= WRITES; k++) {
                long value = k;
                onClock(writerClock, () -> {
                    sentAtNanos.set((int) value, WallClock.monotonicNanos());
                    variables.get(0).set(value);
                    memories.get(0).publishPending();
                });
                pause(writerClock, WRITE_PERIOD_MICROS);
            }
            pause(writerClock, 500_000);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } finally {
            transports.forEach(UdpTransport::close);
            clocks.forEach(WallClock::close);
        }
        long[] sorted = latenciesNanos.stream().mapToLong(Long::longValue).sorted().toArray();
        int expected = (WRITES - WARM_UP_WRITES) * (ROBOTS - 1);
        List<Figure> figures = new ArrayList<>();
        figures.add(new Figure("write-to-visible latency p50", percentile(sorted, 0.50) / 1e6, "ms"));
        figures.add(new Figure("write-to-visible latency p99", percentile(sorted, 0.99) / 1e6, "ms"));
        figures.add(new Figure("updates seen / expected", (double) sorted.length / expected, "fraction"));
        return figures;
    }

    private static double percentile(long[] sorted, double q) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        return sorted[Math.min(sorted.length - 1, (int) Math.floor(q * sorted.length))];
    }

    private static void onClock(WallClock clock, Runnable work) {
        CompletableFuture<Void> done = new CompletableFuture<>();
        clock.execute(() -> {
            work.run();
            done.complete(null);
        });
        await(done);
    }

    private static void pause(WallClock clock, long micros) {
        CompletableFuture<Void> done = new CompletableFuture<>();
        clock.schedule(micros, () -> done.complete(null));
        await(done);
    }

    private static void await(CompletableFuture<Void> future) {
        try {
            future.get(10, TimeUnit.SECONDS);
        } catch (Exception e) {
            throw new IllegalStateException("a robot's clock did not answer: " + e, e);
        }
    }
}
