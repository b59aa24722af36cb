package org.starl.cli.apk;

import java.util.ArrayList;
import java.util.List;
import org.starl.cli.apk.BinaryXml.Attribute;
import org.starl.cli.apk.BinaryXml.Element;

/**
 * The phone app's {@code AndroidManifest.xml}: the package, the SDK levels, the permissions the
 * robot needs at each API level, the launcher activity, the foreground service of the
 * connected-device type, the provider that shares the traces and the program the app runs
 * (docs/deployment.md lists them).
 *
 * @param packageName  the application id, e.g. {@code org.starl.apps.waypointrace}
 * @param label        the name under the icon
 * @param versionCode  the version code
 * @param versionName  the version shown to the user
 * @param program      the program's class, given to the app as {@code org.starl.program} meta-data
 * @param activity     the launcher activity's class
 * @param service      the foreground service's class
 * @param provider     the class of the content provider that shares the traces, read-only: not
 *                     exported, readable through URI grants only
 * @param providerAuthority the provider's authority, e.g. {@code org.starl.apps.waypointrace.traces}
 */
public record AppManifest(String packageName, String label, int versionCode, String versionName, String program,
                          String activity, String service, String provider, String providerAuthority) {
    /** The oldest Android the app installs on: Android 8.0. */
    public static final int MIN_SDK = 26;
    /** The Android whose behaviour the app is written for: Android 15. */
    public static final int TARGET_SDK = 35;
    /** The meta-data key that names the program the app runs. */
    public static final String PROGRAM_META_DATA = "org.starl.program";

    /** The {@code foregroundServiceType} flag {@code connectedDevice} (ServiceInfo.FOREGROUND_SERVICE_TYPE_CONNECTED_DEVICE). */
    static final int FOREGROUND_CONNECTED_DEVICE = 0x10;

    // The framework's attribute resource ids (android.R.attr), which the package manager looks attributes up by.
    private static final int LABEL = 0x01010001;
    private static final int NAME = 0x01010003;
    private static final int EXPORTED = 0x01010010;
    private static final int AUTHORITIES = 0x01010018;
    private static final int GRANT_URI_PERMISSIONS = 0x0101001b;
    private static final int VALUE = 0x01010024;
    private static final int MIN_SDK_VERSION = 0x0101020c;
    private static final int VERSION_CODE = 0x0101021b;
    private static final int VERSION_NAME = 0x0101021c;
    private static final int TARGET_SDK_VERSION = 0x01010270;
    private static final int MAX_SDK_VERSION = 0x01010271;
    private static final int ALLOW_BACKUP = 0x01010280;
    private static final int FOREGROUND_SERVICE_TYPE = 0x01010599;

    /** A permission and the last API level that needs it (0: every level from the first that knows it). */
    record Permission(String name, int maxSdk) {
    }

    /**
     * What the robot needs: the network for its peers and the position feed; Bluetooth for the
     * Create ({@code BLUETOOTH}/{@code BLUETOOTH_ADMIN} up to Android 11, {@code BLUETOOTH_CONNECT}
     * from Android 12, API 31); a foreground service of the connected-device type (API 28 and 34);
     * a wake lock so that the phone's processor runs with the screen off; notifications (API 33).
     */
    static final List<Permission> PERMISSIONS = List.of(
            new Permission("android.permission.INTERNET", 0),
            new Permission("android.permission.ACCESS_NETWORK_STATE", 0),
            new Permission("android.permission.BLUETOOTH", 30),
            new Permission("android.permission.BLUETOOTH_ADMIN", 30),
            new Permission("android.permission.BLUETOOTH_CONNECT", 0),
            new Permission("android.permission.FOREGROUND_SERVICE", 0),
            new Permission("android.permission.FOREGROUND_SERVICE_CONNECTED_DEVICE", 0),
            new Permission("android.permission.POST_NOTIFICATIONS", 0),
            new Permission("android.permission.WAKE_LOCK", 0));

    /** The manifest compiled to Android's binary XML. */
    public byte[] compile() {
        List<Element> children = new ArrayList<>();
        children.add(element("uses-sdk", List.of(Attribute.integer("minSdkVersion", MIN_SDK_VERSION, MIN_SDK),
                Attribute.integer("targetSdkVersion", TARGET_SDK_VERSION, TARGET_SDK))));
        for (Permission p : PERMISSIONS) {
            List<Attribute> attributes = new ArrayList<>();
            attributes.add(Attribute.string("name", NAME, p.name()));
            if (p.maxSdk() > 0) {
                attributes.add(Attribute.integer("maxSdkVersion", MAX_SDK_VERSION, p.maxSdk()));
            }
            children.add(element("uses-permission", attributes));
        }
        Element launcher = new Element("intent-filter", List.of(), List.of(
                element("action", List.of(Attribute.string("name", NAME, "android.intent.action.MAIN"))),
                element("category", List.of(Attribute.string("name", NAME, "android.intent.category.LAUNCHER")))));
        Element application = new Element("application", List.of(
                Attribute.string("label", LABEL, label),
                Attribute.bool("allowBackup", ALLOW_BACKUP, false)), List.of(
                element("meta-data", List.of(Attribute.string("name", NAME, PROGRAM_META_DATA),
                        Attribute.string("value", VALUE, program))),
                new Element("activity", List.of(Attribute.string("name", NAME, activity),
                        Attribute.string("label", LABEL, label),
                        Attribute.bool("exported", EXPORTED, true)), List.of(launcher)),
                element("service", List.of(Attribute.string("name", NAME, service),
                        Attribute.bool("exported", EXPORTED, false),
                        Attribute.flags("foregroundServiceType", FOREGROUND_SERVICE_TYPE, FOREGROUND_CONNECTED_DEVICE))),
                element("provider", List.of(Attribute.string("name", NAME, provider),
                        Attribute.bool("exported", EXPORTED, false),
                        Attribute.string("authorities", AUTHORITIES, providerAuthority),
                        Attribute.bool("grantUriPermissions", GRANT_URI_PERMISSIONS, true)))));
        children.add(application);
        Element manifest = new Element("manifest", List.of(
                Attribute.plain("package", packageName),
                Attribute.integer("versionCode", VERSION_CODE, versionCode),
                Attribute.string("versionName", VERSION_NAME, versionName)), children);
        return BinaryXml.compile(manifest);
    }

    private static Element element(String name, List<Attribute> attributes) {
        return new Element(name, attributes, List.of());
    }

    /**
     * The application id for {@code programClass}: its name in lower case, each part made a
     * valid Java-style identifier, with at least two parts ({@code org.starl.apps.WaypointRace}
     * becomes {@code org.starl.apps.waypointrace}).
     */
    public static String packageFor(String programClass) {
        List<String> parts = new ArrayList<>();
        for (String part : programClass.toLowerCase(java.util.Locale.ROOT).split("\\.")) {
            StringBuilder clean = new StringBuilder();
            for (char c : part.toCharArray()) {
                clean.append(c >= 'a' && c <= 'z' || c >= '0' && c <= '9' || c == '_' ? c : '_');
            }
            if (clean.length() == 0) {
                continue;
            }
            if (!(clean.charAt(0) >= 'a' && clean.charAt(0) <= 'z')) {
                clean.insert(0, 'p');
            }
            parts.add(clean.toString());
        }
        if (parts.size() < 2) {
            parts.add(0, "org.starl.app");
        }
        return String.join(".", parts);
    }

    /** Why {@code name} is no valid application id, or null if it is one. */
    public static String packageProblem(String name) {
        String[] parts = name.split("\\.", -1);
        if (parts.length < 2) {
            return "an application id needs at least two parts separated by '.'";
        }
        for (String part : parts) {
            if (!part.matches("[A-Za-z][A-Za-z0-9_]*")) {
                return "'" + part + "' is not a letter followed by letters, digits or '_'";
            }
        }
        return null;
    }
}
