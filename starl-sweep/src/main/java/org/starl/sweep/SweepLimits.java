package org.starl.sweep;

import org.starl.json.JsonReadLimits;

/** The documented limits of a sweep file (docs/sweeps.md); past one, the file is refused with a located error. */
public final class SweepLimits {
    /** The largest sweep file, bytes. */
    public static final long MAX_FILE_BYTES = 1024 * 1024;
    /** The most runs one sweep expands to. */
    public static final int MAX_RUNS = 1_000_000;
    /** The most scenarios, teams, axes, or values of one axis. */
    public static final int MAX_ENTRIES = 10_000;

    static final JsonReadLimits READ_LIMITS = new JsonReadLimits(32, 64 * 1024, 100, 1_000, 1_000_000);

    private SweepLimits() {
    }
}
