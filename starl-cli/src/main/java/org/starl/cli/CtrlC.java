package org.starl.cli;

import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * Ctrl-C (or SIGTERM) during a command that should finish its work before the JVM exits: the
 * shutdown hook runs {@code onSignal} (e.g. asks the simulation to stop at its next slice), then
 * holds the JVM until the command {@linkplain #close closes} this, at most {@link #WAIT_S}
 * seconds; the process then exits as the JVM does on the signal, 130 for Ctrl-C. Close it only
 * once all output is written: the JVM ends the moment the hook returns.
 */
final class CtrlC implements AutoCloseable {
    /** How long a signal waits for the command to finish writing. */
    static final long WAIT_S = 10;
    private final CountDownLatch finished = new CountDownLatch(1);
    private final Thread hook;
    private volatile boolean signalled;

    private CtrlC(Runnable onSignal, String name) {
        hook = new Thread(() -> {
            signalled = true;
            onSignal.run();
            try {
                finished.await(WAIT_S, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, name);
    }

    /** Runs {@code onSignal} on Ctrl-C or SIGTERM from now until {@link #close}. */
    static CtrlC onSignal(Runnable onSignal, String threadName) {
        CtrlC ctrlC = new CtrlC(onSignal, threadName);
        Runtime.getRuntime().addShutdownHook(ctrlC.hook);
        return ctrlC;
    }

    /** True once a signal came. */
    boolean signalled() {
        return signalled;
    }

    /** The command's work is written: a waiting signal lets the JVM exit; without one, the hook goes. */
    @Override
    public void close() {
        finished.countDown();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // The hook is running: the JVM is exiting after the signal, which is what it waited for.
        }
    }
}
