package org.starl.sim.view;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.concurrent.CountDownLatch;
import org.starl.sim.trace.RecordedRun;

/** {@code starl replay}: a recorded run in the live view's window, or one picture of it. */
public final class Replays {
    private Replays() {
    }

    /**
     * Opens the replay window (on the Swing thread) and waits until the user closes it.
     *
     * @throws InterruptedException if the waiting thread is interrupted
     */
    public static void show(RecordedRun run) throws InterruptedException {
        CountDownLatch closed = new CountDownLatch(1);
        ViewerWindow.show("StarL replay: " + run.scenario(), new ReplayRun(run, closed::countDown));
        closed.await();
    }

    /**
     * The view of {@code run} at {@code tS}, {@code width × height} pixels, drawn off-screen
     * (no display needed): what the window shows, without its controls.
     */
    public static BufferedImage render(RecordedRun run, double tS, int width, int height) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Snapshot snapshot = ReplayRun.frameAt(run, tS, "replay");
        Viewport viewport = new Viewport();
        viewport.fitOnce(snapshot.worldMin(), snapshot.worldMax(), width, height);
        Graphics2D g = image.createGraphics();
        try {
            WorldPainter.paint(g, snapshot, viewport, width, height, -1);
        } finally {
            g.dispose();
        }
        return image;
    }
}
