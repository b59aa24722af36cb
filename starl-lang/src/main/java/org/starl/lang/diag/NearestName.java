package org.starl.lang.diag;

import org.apache.commons.text.similarity.LevenshteinDistance;

/**
 * The "did you mean" of a diagnostic: of the names a program could have meant, the one
 * nearest to what it wrote, by edit distance (Levenshtein: one character inserted, deleted
 * or replaced is one edit). A name is offered only if it is at most a third of the written
 * name's length away (at least one edit, as for {@code actve} and {@code active}), and never
 * if every character would have to change ({@code x} suggests no {@code y}); a name that
 * differs only in case is always offered. Of equally near names the first given wins, so
 * callers list the likeliest first.
 */
public final class NearestName {
    private NearestName() {
    }

    /** The most edits a suggestion for {@code written} may be away: a third of its length, at least one. */
    static int threshold(String written) {
        return Math.max(written.length(), 3) / 3;
    }

    /** The candidate nearest to {@code written} within the threshold, or null; {@code written} itself is never offered. */
    public static String among(String written, Iterable<String> candidates) {
        int threshold = threshold(written);
        LevenshteinDistance distance = new LevenshteinDistance(threshold);
        String best = null;
        int bestDistance = Integer.MAX_VALUE;
        for (String candidate : candidates) {
            if (candidate.equals(written)) {
                continue;
            }
            if (candidate.equalsIgnoreCase(written)) {
                return candidate;
            }
            if (Math.abs(candidate.length() - written.length()) > threshold) {
                continue;
            }
            int edits = distance.apply(written, candidate);
            if (edits >= 0 && edits < written.length() && edits < bestDistance) {
                best = candidate;
                bestDistance = edits;
            }
        }
        return best;
    }

    /** The text a message ends with for {@code suggestion}: {@code ; did you mean 'active'?}, or nothing for null. */
    public static String didYouMean(String suggestion) {
        return suggestion == null ? "" : "; did you mean '" + suggestion + "'?";
    }
}
