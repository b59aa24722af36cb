package org.starl.sweep;

import java.io.IOException;
import java.io.Serializable;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Collections;
import java.util.HexFormat;
import java.util.LinkedHashSet;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/**
 * A sweep as bytes that travel: the sweep file and every file it needs (its scenarios and their
 * programs), each under its path relative to the files' common directory. Unpacked anywhere,
 * the sweep file loads to the same runs in the same order: how a cluster's executors, which
 * share no disk with the machine that submitted the sweep, get it.
 *
 * @param sweepFile where the sweep file is among {@code files}
 * @param files     relative path ({@code /} separated) to the file's bytes, sorted by path
 */
public record SweepBundle(String sweepFile, Map<String, byte[]> files) implements Serializable {
    private static final long serialVersionUID = 1L;

    public SweepBundle {
        files = Collections.unmodifiableMap(new TreeMap<>(files));
    }

    /** The bundle of {@code sweep}: its file, its scenario files and the programs their runs use. */
    public static SweepBundle of(Sweep sweep) {
        Set<Path> needed = new LinkedHashSet<>();
        needed.add(sweep.file().toAbsolutePath().normalize());
        needed.addAll(sweep.scenarios());
        for (RunSpec spec : sweep.runs()) {
            for (Path program : spec.programs()) {
                needed.add(program.toAbsolutePath().normalize());
            }
        }
        Path root = null;
        for (Path file : needed) {
            Path dir = file.getParent();
            root = root == null ? dir : common(root, dir);
        }
        Map<String, byte[]> files = new TreeMap<>();
        for (Path file : needed) {
            try {
                files.put(relative(root, file), Files.readAllBytes(file));
            } catch (IOException e) {
                throw new UncheckedIOException("cannot read " + file + " for the sweep's bundle: " + e.getMessage(), e);
            }
        }
        return new SweepBundle(relative(root, sweep.file().toAbsolutePath().normalize()), files);
    }

    /** Writes the files under {@code dir} and returns where the sweep file is. */
    public Path unpack(Path dir) throws IOException {
        for (Map.Entry<String, byte[]> file : files.entrySet()) {
            Path target = dir.resolve(file.getKey()).normalize();
            if (!target.startsWith(dir.normalize())) {
                throw new IOException("the bundle's path " + file.getKey() + " leaves " + dir);
            }
            Files.createDirectories(target.getParent());
            Files.write(target, file.getValue());
        }
        return dir.resolve(sweepFile);
    }

    /** A digest of every path and byte: equal bundles unpack once per machine. */
    public String digest() {
        try {
            MessageDigest sha = MessageDigest.getInstance("SHA-256");
            for (Map.Entry<String, byte[]> file : files.entrySet()) {
                sha.update(file.getKey().getBytes(java.nio.charset.StandardCharsets.UTF_8));
                sha.update((byte) 0);
                sha.update(Long.toString(file.getValue().length).getBytes(java.nio.charset.StandardCharsets.UTF_8));
                sha.update((byte) 0);
                sha.update(file.getValue());
            }
            return HexFormat.of().formatHex(sha.digest());
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every JVM has SHA-256", e);
        }
    }

    private static Path common(Path a, Path b) {
        Path common = a;
        while (common != null && !b.startsWith(common)) {
            common = common.getParent();
        }
        return common == null ? a.getRoot() : common;
    }

    private static String relative(Path root, Path file) {
        return root.relativize(file).toString().replace(file.getFileSystem().getSeparator(), "/");
    }
}
