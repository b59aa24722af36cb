package org.starl.platforms.android.app;

/**
 * The names the APK's manifest and the app share: its components' classes, the trace provider's
 * authority, the meta-data key naming the program, the service's actions. Plain strings, so
 * that {@code starl android} can write the manifest without loading classes that extend
 * Android's.
 */
public final class AppComponents {
    /** The launcher activity. */
    public static final String ACTIVITY = "org.starl.platforms.android.app.StarlActivity";
    /** The foreground service that runs the robot. */
    public static final String SERVICE = "org.starl.platforms.android.app.RobotService";
    /** The content provider that shares the trace files with other apps (read-only, by URI grant). */
    public static final String PROVIDER = "org.starl.platforms.android.app.TraceProvider";
    /** The application meta-data that names the program's class. */
    public static final String PROGRAM_META_DATA = "org.starl.program";
    /** The service's intent action that starts the robot. */
    public static final String ACTION_START = "org.starl.action.START";
    /** The service's intent action that stops the robot: drive 0, then passive. */
    public static final String ACTION_STOP = "org.starl.action.STOP";
    /** The config file the service runs, in the app's own files. */
    public static final String CONFIG_FILE = "robot.json";

    /** What the package name is followed by to make the trace provider's authority. */
    public static final String TRACE_AUTHORITY_SUFFIX = ".traces";

    /** The trace provider's authority in the app {@code packageName}: {@code PACKAGE.traces}. */
    public static String traceAuthority(String packageName) {
        return packageName + TRACE_AUTHORITY_SUFFIX;
    }

    private AppComponents() {
    }
}
