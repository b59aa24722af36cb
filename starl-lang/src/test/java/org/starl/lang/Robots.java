package org.starl.lang;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import org.starl.lang.diag.SourceFile;
import org.starl.runtime.dsm.DsmConfig;
import org.starl.runtime.dsm.SharedMemory;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.net.MessageChannel;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.program.AppContext;
import org.starl.runtime.program.ProgramExecutor;
import org.starl.runtime.program.StarlProgram;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;
import org.starl.runtime.vars.VariableHolder;

/**
 * A few robots running one compiled program on a manual clock, their shared memories joined
 * by an in-test bus that delivers every message at once: enough runtime to watch a program
 * step through its blocks.
 */
final class Robots {
    static final long PERIOD_MICROS = 100_000;

    final ManualClock clock = new ManualClock();
    final List<Robot> robots = new ArrayList<>();

    /** One robot: its variables, shared memory, program and what it did. */
    static final class Robot {
        final VariableHolder holder;
        final VariableHolder.ControllerPort controller;
        final VariableHolder.PositionPort position;
        final SharedMemory shared;
        final StarlProgram program;
        final ProgramExecutor executor;
        final List<String> blocks = new ArrayList<>();
        final List<String> log = new ArrayList<>();
        final List<String> stops = new ArrayList<>();

        Robot(Robots group, int id, int count, Class<? extends StarlProgram> type, List<ItemPosition> inputs,
              String platform, int dims) {
            TraceSink trace = new TraceSink() {
                @Override
                public void block(long timeMicros, String name) {
                    blocks.add(name);
                }

                @Override
                public void log(long timeMicros, String text) {
                    log.add(text);
                }

                @Override
                public void programStopped(long timeMicros, String reason) {
                    stops.add(reason);
                }
            };
            RandomSource random = RandomSource.seeded(42 + id);
            holder = new VariableHolder(group.clock, trace);
            controller = holder.claimControllerPort();
            position = holder.claimPositionPort();
            shared = new SharedMemory(group.new Channel(id), count, group.clock, random.split(), trace, DsmConfig.DEFAULT);
            AppContext ctx = new AppContext(id, count, platform, dims, group.clock, holder, shared, inputs,
                    Obstacles.NONE, random.split(), trace, null);
            program = CompilationResult.instantiate(type, ctx);
            executor = new ProgramExecutor(program, ctx, group.clock, shared, random.split(), trace, PERIOD_MICROS);
        }
    }

    /** The group's bus: a broadcast reaches every other robot's subscribers at once. */
    final class Channel implements MessageChannel {
        final int self;
        final Map<MessageKind, MessageHandler> handlers = new EnumMap<>(MessageKind.class);

        Channel(int self) {
            this.self = self;
            channels.add(this);
        }

        @Override
        public int selfId() {
            return self;
        }

        @Override
        public void broadcast(MessageKind kind, byte[] payload) {
            for (Channel other : channels) {
                if (other.self != self) {
                    other.deliver(self, kind, payload);
                }
            }
        }

        @Override
        public void send(int peerId, MessageKind kind, byte[] payload) {
            channels.get(peerId).deliver(self, kind, payload);
        }

        @Override
        public void subscribe(MessageKind kind, MessageHandler handler) {
            handlers.put(kind, handler);
        }

        void deliver(int sender, MessageKind kind, byte[] payload) {
            MessageHandler handler = handlers.get(kind);
            if (handler != null) {
                handler.onMessage(sender, payload);
            }
        }
    }

    private final List<Channel> channels = new ArrayList<>();

    /** {@code count} robots running {@code type}, each given {@code inputs}, on no named platform, measuring in the plane. */
    Robots(Class<? extends StarlProgram> type, int count, List<ItemPosition> inputs) {
        this(type, count, inputs, AppContext.NO_PLATFORM, 2);
    }

    /** {@code count} robots of {@code platform} (measuring in {@code dims} dimensions) running {@code type}. */
    Robots(Class<? extends StarlProgram> type, int count, List<ItemPosition> inputs, String platform, int dims) {
        for (int id = 0; id < count; id++) {
            robots.add(new Robot(this, id, count, type, inputs, platform, dims));
        }
    }

    Robot robot(int id) {
        return robots.get(id);
    }

    /** Starts every robot's program loop. */
    Robots start() {
        robots.forEach(robot -> robot.executor.start());
        return this;
    }

    /** Runs {@code iterations} program periods. */
    void run(int iterations) {
        for (int i = 0; i < iterations; i++) {
            clock.advanceBy(PERIOD_MICROS);
        }
    }

    /** Compiles a program and loads its class; fails the test with the diagnostics if it does not compile. */
    static Class<? extends StarlProgram> compile(String name, String text) {
        StringBuilder errors = new StringBuilder();
        CompilationResult result = new StarlCompiler().compile(new SourceFile(name, text),
                d -> errors.append(d.format()).append('\n'));
        if (!result.succeeded()) {
            throw new AssertionError("does not compile:\n" + errors);
        }
        return result.loadProgram(Robots.class.getClassLoader());
    }
}
