package org.starl.cli;

import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.starl.runtime.net.RejectReason;
import org.starl.runtime.position.FeedNeighbours;

/**
 * What a real robot refused since it started: received frames by the reason they were
 * rejected, datagrams its transport dropped, and what its position feed dropped. {@code starl
 * run} shows it in its status line and summary and writes it to the trace as a
 * {@code rejected} event (docs/simulator.md, the trace format).
 *
 * @param frames                    rejected frames by reason, every reason present
 * @param droppedDatagrams          datagrams the UDP transport dropped, in or out: oversized, a queue full, a
 *                                  send that failed, or still queued when it closed
 * @param malformedLines            feed lines that were not a fix
 * @param foreignDatagrams          feed datagrams from a sender not in {@code positions.sources}
 * @param implausibleFixes          fixes of this robot dropped as implausible
 * @param implausibleNeighbourFixes fixes of other bodies dropped as implausible
 * @param ignoredBodies             fixes of new bodies ignored because the neighbour table was full
 */
record RejectionCounts(Map<RejectReason, Long> frames, long droppedDatagrams, long malformedLines,
                       long foreignDatagrams, long implausibleFixes, long implausibleNeighbourFixes,
                       long ignoredBodies) {

    /** Copies {@code frames}, filling absent reasons with 0. */
    RejectionCounts {
        EnumMap<RejectReason, Long> copy = new EnumMap<>(RejectReason.class);
        for (RejectReason reason : RejectReason.values()) {
            copy.put(reason, frames.getOrDefault(reason, 0L));
        }
        frames = copy;
    }

    /**
     * Frames that are not a StarL frame this robot can read: truncated, wrong magic, version,
     * length or kind, or a payload its handler could not read.
     */
    long badFrames() {
        return frames.get(RejectReason.TRUNCATED) + frames.get(RejectReason.BAD_MAGIC)
                + frames.get(RejectReason.UNSUPPORTED_VERSION) + frames.get(RejectReason.BAD_LENGTH)
                + frames.get(RejectReason.UNKNOWN_KIND) + frames.get(RejectReason.MALFORMED_PAYLOAD);
    }

    /** Frames whose tag did not match: a wrong group key, corruption or forgery. */
    long wrongKeyFrames() {
        return frames.get(RejectReason.BAD_TAG);
    }

    /** Authentic frames seen before. */
    long replayedFrames() {
        return frames.get(RejectReason.REPLAYED);
    }

    /** Frames of another robot group on the same network. */
    long otherGroupFrames() {
        return frames.get(RejectReason.WRONG_GROUP);
    }

    /** Every rejected frame but this robot's own multicast echoes, which are expected. */
    long rejectedFrames() {
        return badFrames() + wrongKeyFrames() + replayedFrames() + otherGroupFrames();
    }

    /** The counts in one line, as the status line and the summary show them. */
    String describe() {
        StringBuilder text = new StringBuilder(String.format(Locale.ROOT,
                "rejected: frames %d (bad %d, key %d, replay %d, other group %d)  feed lines %d  "
                        + "fixes %d implausible (own %d, others %d), datagrams %d foreign",
                rejectedFrames(), badFrames(), wrongKeyFrames(), replayedFrames(), otherGroupFrames(), malformedLines,
                implausibleFixes + implausibleNeighbourFixes, implausibleFixes, implausibleNeighbourFixes,
                foreignDatagrams));
        if (droppedDatagrams > 0) {
            text.append("  transport dropped ").append(droppedDatagrams)
                    .append(" datagrams (oversized, queues full, sends failed)");
        }
        if (ignoredBodies > 0) {
            text.append("  ignored ").append(ignoredBodies).append(" fixes of bodies beyond the ")
                    .append(FeedNeighbours.MAX_BODIES).append(" kept");
        }
        return text.toString();
    }

    /** The trace's {@code frames} object: every reason, in camel case, in the reasons' order. */
    Map<String, Long> frameFields() {
        Map<String, Long> fields = new LinkedHashMap<>();
        for (Map.Entry<RejectReason, Long> entry : frames.entrySet()) {
            fields.put(camelCase(entry.getKey().name()), entry.getValue());
        }
        return fields;
    }

    /** The trace's {@code feed} object. */
    Map<String, Long> feedFields() {
        Map<String, Long> fields = new LinkedHashMap<>();
        fields.put("malformedLines", malformedLines);
        fields.put("foreignDatagrams", foreignDatagrams);
        fields.put("implausibleFixes", implausibleFixes);
        fields.put("implausibleNeighbourFixes", implausibleNeighbourFixes);
        fields.put("ignoredBodies", ignoredBodies);
        return fields;
    }

    private static String camelCase(String enumName) {
        StringBuilder out = new StringBuilder();
        boolean upper = false;
        for (char c : enumName.toLowerCase(Locale.ROOT).toCharArray()) {
            if (c == '_') {
                upper = true;
            } else {
                out.append(upper ? Character.toUpperCase(c) : c);
                upper = false;
            }
        }
        return out.toString();
    }
}
