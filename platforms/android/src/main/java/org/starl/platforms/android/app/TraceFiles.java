package org.starl.platforms.android.app;

import java.io.File;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;

/**
 * The phone's trace directory: each run's trace {@code robotID.jsonl}, the run before it kept
 * as {@code robotID.previous.jsonl}, and which of them a content URI's path names when the
 * app shares one ({@link TraceProvider}). Only a trace file directly in the directory is ever
 * named: a path of more than one segment, a {@code ..}, a hidden file, a link that leads out
 * of the directory or a name no run writes is refused, so nothing else of the folder (the
 * pushed robot config, with its group key) can be read through the provider. Free of Android
 * classes, so the JVM tests check it.
 */
final class TraceFiles {
    /** The MIME type of a trace: one JSON object a line. */
    static final String MIME_TYPE = "application/x-ndjson";
    /** {@code OpenableColumns.DISPLAY_NAME}: the name a receiving app gives the file. */
    static final String DISPLAY_NAME = "_display_name";
    /** {@code OpenableColumns.SIZE}: the file's length in bytes. */
    static final String SIZE = "_size";

    private static final Pattern TRACE_NAME = Pattern.compile("robot[0-9]+(\\.previous)?\\.jsonl");
    private static final Pattern CURRENT_NAME = Pattern.compile("robot[0-9]+\\.jsonl");

    private final File directory;

    /** The traces in {@code directory}. */
    TraceFiles(File directory) {
        this.directory = directory;
    }

    /** The directory the traces are written to. */
    File directory() {
        return directory;
    }

    /** Where the run of robot {@code robotId} writes its trace. */
    File current(int robotId) {
        return new File(directory, "robot" + robotId + ".jsonl");
    }

    /** Where the trace of robot {@code robotId}'s run before the current one is kept. */
    File previous(int robotId) {
        return new File(directory, "robot" + robotId + ".previous.jsonl");
    }

    /**
     * The trace of the last run on this phone: of the {@code robotID.jsonl} files, the one
     * written last (of equal times, the first by name); null if the directory holds none. This
     * is the trace to share when this process has run no robot yet (the app was restarted).
     */
    File lastRun() {
        File[] files = directory.listFiles();
        File last = null;
        if (files == null) {
            return null;
        }
        for (File file : files) {
            if (!CURRENT_NAME.matcher(file.getName()).matches() || !file.isFile()) {
                continue;
            }
            if (last == null || file.lastModified() > last.lastModified()
                    || file.lastModified() == last.lastModified() && file.getName().compareTo(last.getName()) < 0) {
                last = file;
            }
        }
        return last;
    }

    /**
     * The trace file that the content URI path {@code uriPath} (decoded, as {@code Uri.getPath()}
     * gives it) names: {@code /robot0.jsonl} is {@code robot0.jsonl} of the directory.
     *
     * @throws FileNotFoundException if the path names no trace of the directory, or one that
     *                               does not exist; the message says which
     */
    File file(String uriPath) throws FileNotFoundException {
        String name = traceName(uriPath);
        if (name == null) {
            throw new FileNotFoundException("not a trace of this app: " + uriPath
                    + " (only robotID.jsonl and robotID.previous.jsonl of " + directory + " are shared)");
        }
        File file = new File(directory, name);
        if (!file.isFile()) {
            throw new FileNotFoundException("no trace " + name + " in " + directory);
        }
        try {
            File parent = file.getCanonicalFile().getParentFile();
            if (parent == null || !parent.equals(directory.getCanonicalFile())) {
                throw new FileNotFoundException("not a trace of this app: " + name + " leads out of " + directory);
            }
        } catch (FileNotFoundException e) {
            throw e;
        } catch (IOException e) {
            throw new FileNotFoundException("cannot resolve " + file + ": " + e.getMessage());
        }
        return file;
    }

    /**
     * The content URI path that names {@code trace}: {@code /robot0.jsonl}.
     *
     * @throws FileNotFoundException if {@code trace} is not a trace file of this directory
     */
    String uriPath(File trace) throws FileNotFoundException {
        String name = trace.getName();
        if (!TRACE_NAME.matcher(name).matches()
                || !new File(directory, name).getAbsoluteFile().equals(trace.getAbsoluteFile())) {
            throw new FileNotFoundException(trace + " is not a trace of " + directory);
        }
        return "/" + name;
    }

    /** The MIME type of what {@code uriPath} names: a trace's, or null if it names no trace. */
    static String mimeType(String uriPath) {
        return traceName(uriPath) == null ? null : MIME_TYPE;
    }

    /** The name a receiving app shows and saves the trace under: its file name. */
    static String displayName(File trace) {
        return trace.getName();
    }

    /** The trace's length now, in bytes (it grows while its robot runs). */
    static long sizeBytes(File trace) {
        return trace.length();
    }

    /**
     * The columns to answer a query for {@code projection} with: those of {@link #DISPLAY_NAME}
     * and {@link #SIZE} it asks for, in its order (others are left out, as receiving apps ask
     * for more than a file has); both for a null projection.
     */
    static String[] columns(String[] projection) {
        if (projection == null) {
            return new String[] {DISPLAY_NAME, SIZE};
        }
        List<String> known = new ArrayList<>();
        for (String column : projection) {
            if (DISPLAY_NAME.equals(column) || SIZE.equals(column)) {
                known.add(column);
            }
        }
        return known.toArray(new String[0]);
    }

    /** The values of {@code columns} (from {@link #columns}) for {@code trace}. */
    static Object[] row(String[] columns, File trace) {
        Object[] values = new Object[columns.length];
        for (int i = 0; i < columns.length; i++) {
            values[i] = DISPLAY_NAME.equals(columns[i]) ? displayName(trace) : Long.valueOf(sizeBytes(trace));
        }
        return values;
    }

    /**
     * Refuses any open {@code mode} but read ({@code "r"}): the traces are shared read-only.
     *
     * @throws FileNotFoundException for a mode that writes, appends or truncates
     */
    static void checkReadOnly(String mode) throws FileNotFoundException {
        if (!"r".equals(mode)) {
            throw new FileNotFoundException("the traces are shared read-only, not opened with mode '" + mode + "'");
        }
    }

    /** The trace's file name if {@code uriPath} is {@code /NAME} with NAME a trace's, else null. */
    private static String traceName(String uriPath) {
        if (uriPath == null || !uriPath.startsWith("/")) {
            return null;
        }
        String name = uriPath.substring(1);
        return TRACE_NAME.matcher(name).matches() ? name : null;
    }
}
