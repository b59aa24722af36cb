package org.starl.cli;

/** Lets AWT draw off-screen when no window is wanted. */
final class Headless {
    private Headless() {
    }

    /**
     * Asks for headless AWT unless a window was asked for earlier in this JVM; it must be set
     * before AWT's toolkit first loads, which drawing a chart does.
     */
    static void ensure() {
        if (System.getProperty("java.awt.headless") == null) {
            System.setProperty("java.awt.headless", "true");
        }
    }
}
