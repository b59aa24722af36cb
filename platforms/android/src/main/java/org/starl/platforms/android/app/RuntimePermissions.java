package org.starl.platforms.android.app;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;

/**
 * Which permissions the app must ask the user for, by API level, and whether the robot may
 * start. Bluetooth is granted at install time up to Android 11; from Android 12 (API 31)
 * {@code BLUETOOTH_CONNECT} is a run-time permission, and without it the Create cannot be
 * reached. From Android 13 (API 33) notifications are one too: the robot runs without it, but
 * its notification (state and Stop) then shows only in the task manager.
 *
 * @param sdk     the phone's API level ({@code Build.VERSION.SDK_INT})
 * @param granted whether a permission is granted
 */
public record RuntimePermissions(int sdk, Predicate<String> granted) {
    /** Connecting to a paired Bluetooth device, from API 31. */
    public static final String BLUETOOTH_CONNECT = "android.permission.BLUETOOTH_CONNECT";
    /** Posting notifications, from API 33. */
    public static final String POST_NOTIFICATIONS = "android.permission.POST_NOTIFICATIONS";

    /** The run-time permissions of this API level, granted or not. */
    public List<String> runtime() {
        List<String> names = new ArrayList<>();
        if (sdk >= 31) {
            names.add(BLUETOOTH_CONNECT);
        }
        if (sdk >= 33) {
            names.add(POST_NOTIFICATIONS);
        }
        return names;
    }

    /** The run-time permissions not granted yet: what to ask for. */
    public List<String> missing() {
        List<String> names = new ArrayList<>();
        for (String name : runtime()) {
            if (!granted.test(name)) {
                names.add(name);
            }
        }
        return names;
    }

    /** True if the robot may start: the Create can be reached. */
    public boolean mayStart() {
        return !missing().contains(BLUETOOTH_CONNECT);
    }

    /** What the user should know about the permissions still missing; empty if none is. */
    public String explanation() {
        List<String> missing = missing();
        StringBuilder text = new StringBuilder();
        if (missing.contains(BLUETOOTH_CONNECT)) {
            text.append("The robot cannot start: allow \"Nearby devices\" (Bluetooth) for this app, "
                    + "here or in Settings > Apps.");
        }
        if (missing.contains(POST_NOTIFICATIONS)) {
            text.append(text.length() == 0 ? "" : "\n").append("Notifications are off: the robot's state and its "
                    + "Stop button show only here and in the task manager.");
        }
        return text.toString();
    }
}
