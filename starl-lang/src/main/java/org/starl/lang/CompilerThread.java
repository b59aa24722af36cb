package org.starl.lang;

import java.util.function.Supplier;

/**
 * Runs a compilation on a thread of its own with a large stack. Every stage, javac included,
 * walks the program recursively, one stack frame or more per level of nesting; on a caller's
 * thread (often 512 KB to 1 MB of stack) javac overflowed on an expression 300 calls deep,
 * far inside the language's limits. On this thread's stack every program within the limits
 * (docs/language.md, "Limits") compiles, whatever thread asked for it.
 */
final class CompilerThread {
    /**
     * The stack of the compiler's thread. Only the pages a compilation touches are ever
     * committed, so a small program costs no more than on any other thread.
     */
    static final long STACK_BYTES = 512L * 1024 * 1024;

    private CompilerThread() {
    }

    /**
     * Runs {@code work} on a new thread named {@code starl-compiler} and waits for it; what it
     * returns or throws is returned or thrown here. An interrupt of the waiting thread does not
     * abandon the compilation (javac cannot be stopped half-way); it is kept for the caller.
     */
    static <T> T run(Supplier<T> work) {
        Outcome<T> outcome = new Outcome<>();
        Thread thread = new Thread(null, () -> outcome.run(work), "starl-compiler", STACK_BYTES);
        thread.setDaemon(true);
        thread.start();
        boolean interrupted = false;
        while (true) {
            try {
                thread.join();
                break;
            } catch (InterruptedException e) {
                interrupted = true;
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
        return outcome.get();
    }

    /** What the compiler's thread produced: a value or what it threw. */
    private static final class Outcome<T> {
        private T value;
        private Throwable failure;

        void run(Supplier<T> work) {
            try {
                value = work.get();
            } catch (Throwable t) {
                failure = t;
            }
        }

        T get() {
            if (failure instanceof RuntimeException runtime) {
                throw runtime;
            }
            if (failure instanceof Error error) {
                throw error;
            }
            if (failure != null) {
                // A Supplier throws no checked exception; anything else is a bug of this class.
                throw new IllegalStateException(failure);
            }
            return value;
        }
    }
}
