package org.starl.sim.view;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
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
     * Writes {@code run} as an animated GIF of {@code width × height} pixels into {@code file}:
     * {@code framesPerS} frames for each second of the GIF, the run played at {@code speed}
     * times real time from 0 to its end, each frame the picture {@link #render} makes (off-screen).
     *
     * @return the number of frames written
     * @throws IOException if the file cannot be written
     */
    public static int writeGif(RecordedRun run, Path file, int width, int height, int framesPerS, double speed)
            throws IOException {
        int frames = gifFrames(run.endS(), framesPerS, speed);
        // GIF counts delays in hundredths of a second.
        int delayCentis = Math.max(2, Math.round(100f / framesPerS));
        try (AnimatedGif gif = new AnimatedGif(file, delayCentis)) {
            for (int i = 0; i < frames; i++) {
                double t = Math.min(run.endS(), i * speed / framesPerS);
                gif.add(render(run, t, width, height));
            }
            return gif.frames();
        }
    }

    /** How many frames a GIF of a run of {@code endS} seconds has: one per frame time, the last at the end. */
    public static int gifFrames(double endS, int framesPerS, double speed) {
        return (int) Math.ceil(endS / speed * framesPerS - 1e-9) + 1;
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
