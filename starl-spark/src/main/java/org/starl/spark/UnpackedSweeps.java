package org.starl.spark;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentMap;
import java.util.stream.Stream;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepBundle;
import org.starl.sweep.SweepException;
import org.starl.sweep.SweepLoader;

/**
 * The sweeps this JVM has unpacked, by their bundle's digest. An executor is given many runs of
 * one sweep, often several at once (one per core); the first of them unpacks the bundle into a
 * temporary directory, loads the sweep and compiles its programs, the others wait for that and
 * share it. The directories are deleted when the JVM ends: the runs read their scenario files
 * from them until then.
 */
final class UnpackedSweeps {
    private static final ConcurrentMap<String, LoadedSweep> BY_DIGEST = new ConcurrentHashMap<>();
    private static final List<Path> DIRECTORIES = new ArrayList<>();

    static {
        Runtime.getRuntime().addShutdownHook(new Thread(UnpackedSweeps::deleteDirectories, "starl-sweep-cleanup"));
    }

    private UnpackedSweeps() {
    }

    /** The sweep of {@code bundle}, unpacked and loaded on the first call for its content in this JVM. */
    static LoadedSweep of(SweepBundle bundle) {
        return BY_DIGEST.computeIfAbsent(bundle.digest(), digest -> unpack(bundle, digest));
    }

    private static LoadedSweep unpack(SweepBundle bundle, String digest) {
        Path sweepFile;
        try {
            Path dir = Files.createTempDirectory("starl-sweep-" + digest.substring(0, 16) + "-");
            synchronized (DIRECTORIES) {
                DIRECTORIES.add(dir);
            }
            sweepFile = bundle.unpack(dir);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot unpack the sweep into a temporary directory: " + e.getMessage(), e);
        }
        try {
            Sweep sweep = new SweepLoader().load(sweepFile);
            return new LoadedSweep(sweep, new RunExecutor(sweep));
        } catch (SweepException e) {
            // The driver loaded the same bytes without an error: this executor differs from it.
            throw new IllegalStateException("the sweep loaded on the driver is refused on this executor: "
                    + e.getMessage(), e);
        }
    }

    private static void deleteDirectories() {
        synchronized (DIRECTORIES) {
            for (Path dir : DIRECTORIES) {
                try (Stream<Path> files = Files.walk(dir)) {
                    files.sorted(Comparator.reverseOrder()).forEach(file -> file.toFile().delete());
                } catch (IOException | UncheckedIOException e) {
                    // What is left is in the system's temporary directory, the system's to clean.
                }
            }
        }
    }
}
