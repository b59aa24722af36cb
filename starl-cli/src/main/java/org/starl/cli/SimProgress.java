package org.starl.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import org.starl.runtime.time.Clock;
import org.starl.runtime.time.WallClock;
import org.starl.sim.engine.Simulation;
import org.starl.sim.text.Counted;

/**
 * What {@code starl sim} tells on stderr while it works (docs/simulator.md, Options): the step of
 * the set-up it is at (loading the scenario, compiling a program, starting the robots), then the
 * virtual time the run has reached, its speed over real time, the robots and the messages sent.
 * Nothing for the first {@link #QUIET_NANOS} (a quick run prints its summary only); then, on a
 * terminal, a bar redrawn five times a second, otherwise a line every five seconds. It prints
 * from the wall clock's thread, not the run's, so one long slice of the run (a thousand robots
 * planning at once) still shows that the command is alive, and for how long it has been at that
 * virtual time. It writes to stderr only: never the summary on stdout, never the trace. It also
 * paces the run to {@code --speed}.
 */
final class SimProgress implements Simulation.Observer, AutoCloseable {
    /** How long the command works before it first says what it is doing. */
    static final long QUIET_NANOS = 2_000_000_000L;
    private static final long BAR_EVERY_NANOS = 200_000_000L;
    private static final long LINE_EVERY_NANOS = 5_000_000_000L;
    private static final int BAR_WIDTH = 30;

    /** The run as last published by its thread: immutable, so the printing thread reads it whole. */
    private record RunState(double tS, long messages, long atNanos) {
    }

    private final PrintWriter err;
    private final WallClock wall;
    private final boolean terminal;
    private final long startNanos = WallClock.monotonicNanos();
    private final long everyNanos;
    private final Clock.TaskHandle ticker;
    private volatile String phase = "";
    private volatile RunState run;
    private volatile double untilS;
    private volatile int robots;
    private Double speed;
    private long runStartNanos;
    private long lastPrintNanos;
    private boolean barShown;
    private boolean closed;

    /**
     * Reports on {@code err}, ticking on {@code wall}: as a bar if {@code terminal}, else as lines;
     * silent for {@code quietNanos}, then every {@code everyNanos} (0: the default of the mode).
     */
    SimProgress(PrintWriter err, WallClock wall, boolean terminal, long quietNanos, long everyNanos) {
        this.err = err;
        this.wall = wall;
        this.terminal = terminal;
        this.everyNanos = everyNanos > 0 ? everyNanos : terminal ? BAR_EVERY_NANOS : LINE_EVERY_NANOS;
        this.lastPrintNanos = startNanos + quietNanos - this.everyNanos;
        long tickMicros = Math.max(1_000, Math.min(this.everyNanos, BAR_EVERY_NANOS) / 1_000);
        this.ticker = wall.schedulePeriodic(tickMicros, tickMicros, this::tick);
    }

    /** Reports as {@code starl sim} does: a bar on a terminal, lines otherwise, after two quiet seconds. */
    static SimProgress forSim(PrintWriter err, WallClock wall) {
        return new SimProgress(err, wall, System.console() != null, QUIET_NANOS, 0);
    }

    /** The step of the set-up now under way, e.g. {@code "compiling patrol.starl (1 of 2)"}. */
    void phase(String text) {
        phase = text;
    }

    /**
     * The set-up is over: the run of {@code robotCount} robots to {@code until} seconds begins, paced
     * to {@code pace} times real time (null: as fast as it goes).
     */
    void running(double until, Double pace, int robotCount) {
        untilS = until;
        speed = pace;
        robots = robotCount;
        runStartNanos = WallClock.monotonicNanos();
        run = new RunState(0, 0, runStartNanos);
    }

    /** Seconds since the run began (since {@link #running}). */
    double elapsedSeconds() {
        return (WallClock.monotonicNanos() - runStartNanos) / 1e9;
    }

    @Override
    public void afterSlice(Simulation simulation) {
        long now = WallClock.monotonicNanos();
        run = new RunState(simulation.nowS(), simulation.messagesSent(), now);
        if (speed != null) {
            pace(simulation.nowS() / speed - (now - runStartNanos) / 1e9);
        }
    }

    private void pace(double aheadS) {
        if (aheadS > 0.001) {
            CountDownLatch waited = new CountDownLatch(1);
            wall.schedule((long) (aheadS * 1e6), waited::countDown);
            try {
                waited.await();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    /** On the wall clock's thread: prints the state if it is time to. */
    private synchronized void tick() {
        long now = WallClock.monotonicNanos();
        // Nothing to tell before the first step of the set-up is named (a tick can come first).
        if (closed || now - lastPrintNanos < everyNanos || run == null && phase.isEmpty()) {
            return;
        }
        lastPrintNanos = now;
        String line = describe(now);
        if (terminal) {
            // Spaces wipe what a longer line before left.
            err.print("\r" + line + "    ");
            barShown = true;
        } else {
            err.println("sim: " + line);
        }
        err.flush();
    }

    private String describe(long now) {
        RunState state = run;
        if (state == null) {
            return phase + "... " + seconds(now - startNanos);
        }
        double t = state.tS();
        double runS = (state.atNanos() - runStartNanos) / 1e9;
        String line = String.format(Locale.ROOT, "%7.1f / %.1f s  %s  %s  %s", t, untilS,
                runS <= 0 ? "-" : String.format(Locale.ROOT, "%.0fx", t / runS), Counted.of(robots, "robot"),
                Counted.of(state.messages(), "message"));
        long stuckNanos = now - state.atNanos();
        if (stuckNanos >= QUIET_NANOS) {
            // One slice is taking long: say so rather than look hung.
            line += String.format(Locale.ROOT, "  (at %.2f s of virtual time for %s)", t, seconds(stuckNanos));
        }
        if (terminal) {
            int width = BAR_WIDTH;
            int filled = (int) Math.round(width * Math.min(1, untilS > 0 ? t / untilS : 0));
            line = "[" + "#".repeat(filled) + ".".repeat(width - filled) + "] " + line;
        }
        return line;
    }

    private static String seconds(long nanos) {
        return String.format(Locale.ROOT, "%.0f s", nanos / 1e9);
    }

    /**
     * Prints {@code line} on stderr now (a program's log line): on a terminal the bar is wiped
     * first and drawn again below the line at the next tick, so the two do not garble each other.
     */
    synchronized void message(String line) {
        if (barShown) {
            err.print("\r" + " ".repeat(BAR_WIDTH + 80) + "\r");
            barShown = false;
        }
        err.println(line);
        err.flush();
    }

    /** Stops reporting; a bar on the terminal is ended with its line, so that what follows starts on a new one. */
    @Override
    public synchronized void close() {
        if (closed) {
            return;
        }
        closed = true;
        ticker.cancel();
        if (barShown) {
            err.println();
            err.flush();
        }
    }
}
