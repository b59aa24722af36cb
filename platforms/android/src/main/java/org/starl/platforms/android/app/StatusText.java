package org.starl.platforms.android.app;

import java.util.ArrayList;
import java.util.List;

/** The words of the notification and of the activity's status line for a {@link RobotStatus}. */
public final class StatusText {
    private StatusText() {
    }

    /** The title: {@code Robot 0: running}. */
    public static String title(RobotStatus s) {
        String robot = s.robotId() >= 0 ? "Robot " + s.robotId() : "Robot";
        switch (s.state()) {
            case CONNECTING:
                return robot + ": connecting to the Create";
            case WAITING_FOR_FIX:
                return robot + ": waiting for the first position fix";
            case RUNNING:
                return robot + ": running";
            case HOLDING:
                return robot + ": holding (no position fix)";
            case FAILED:
                return robot + ": failed, stopped";
            default:
                return robot + ": stopped";
        }
    }

    /** The facts, one a line: fix age, flags, peers heard, last log line. */
    public static List<String> lines(RobotStatus s) {
        List<String> lines = new ArrayList<>();
        if (s.state() != RobotStatus.State.STOPPED && s.state() != RobotStatus.State.CONNECTING) {
            lines.add(s.fixAgeMs() < 0 ? "position: no fix yet" : "position: fix " + age(s.fixAgeMs()) + " ago"
                    + (s.fixAgeMs() > s.staleMs() ? " (stale)" : ""));
            lines.add("flags: " + flags(s));
            lines.add("peers heard: " + s.peersHeard() + " of " + s.peers());
        }
        if (!s.lastLine().isEmpty()) {
            lines.add("last: " + s.lastLine());
        }
        return lines;
    }

    /** All of it as one text, the lines separated by newlines. */
    public static String text(RobotStatus s) {
        return String.join("\n", lines(s));
    }

    private static String flags(RobotStatus s) {
        List<String> set = new ArrayList<>();
        if (s.active()) {
            set.add("active");
        }
        if (s.done()) {
            set.add("done");
        }
        if (s.failed()) {
            set.add("failed");
        }
        return set.isEmpty() ? "none" : String.join(", ", set);
    }

    private static String age(long ms) {
        if (ms < 10_000) {
            return ms + " ms";
        }
        if (ms < 120_000) {
            return ms / 1000 + " s";
        }
        return ms / 60_000 + " min";
    }
}
