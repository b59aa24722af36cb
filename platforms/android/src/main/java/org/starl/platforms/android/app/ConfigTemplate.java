package org.starl.platforms.android.app;

/** The config the app offers before one was loaded: every key, with values to replace. */
public final class ConfigTemplate {
    private ConfigTemplate() {
    }

    /** A config for {@code program} with placeholder addresses (docs/deployment.md explains each key). */
    public static String text(String program) {
        // JSON has no comments: what to replace is said on the screen and in docs/deployment.md.
        return "{\n"
                + "  \"id\": 0,\n"
                + "  \"participants\": [\"192.168.1.10:7001\", \"192.168.1.11:7001\"],\n"
                + "  \"groupKey\": {\"passphrase\": \"the lab's secret\"},\n"
                + "  \"bluetooth\": \"00:06:66:4A:1B:2C\",\n"
                + "  \"positions\": {\"port\": 9001, \"name\": \"create0\", \"staleMs\": 500},\n"
                + "  \"world\": {\"min\": [0, 0, 0], \"max\": [6000, 4000, 3000],\n"
                + "            \"obstacles\": []},\n"
                + "  \"inputs\": {\"waypoints\": [[1000, 1000], [5000, 1000], [5000, 3000]]},\n"
                + "  \"program\": \"" + program + "\"\n"
                + "}\n";
    }
}
