package org.starl.sweep.falsify;

import org.starl.json.JsonReadLimits;

/** The documented limits of a search file (docs/falsify.md); past one, the file is refused with a located error. */
public final class SearchLimits {
    /** The largest search file, bytes. */
    public static final long MAX_FILE_BYTES = 1024 * 1024;
    /** The most parameters one search varies. */
    public static final int MAX_PARAMETERS = 100;
    /** The most runs one search makes. */
    public static final int MAX_BUDGET = 100_000;
    /** The most CMA-ES searches side by side. */
    public static final int MAX_SEARCHES = 100;
    /** The most box corners checked one by one before any run: the box's corners if it has at most 6 parameters. */
    static final int MAX_CORNER_CHECK_PARAMETERS = 6;

    static final JsonReadLimits READ_LIMITS = new JsonReadLimits(32, 64 * 1024, 100, 1_000, 1_000_000);

    private SearchLimits() {
    }
}
