package org.starl.platforms.fakes.create;

import java.util.Locale;
import org.starl.platforms.fakes.Narration;
import org.starl.platforms.irobotcreate.driver.OiMode;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.time.Clock;

/**
 * Tells a person what the fake Create does: every mode change at once; drive commands at most
 * once a report period (the latest, with how many came), and only when the wheels are asked for
 * other speeds than last told, so a driver's 20 commands a second do not flood the screen; drive
 * commands ignored outside safe and full mode, counted the same way; and the pose each period
 * while it moves.
 */
public final class CreateNarrator implements FakeCreate.Observer {
    private final Narration narration;
    private final FakeCreate fake;
    private int drives;
    private int leftMmPerS;
    private int rightMmPerS;
    private int printedLeftMmPerS;
    private int printedRightMmPerS;
    private int ignored;
    private OiMode ignoredIn;
    private volatile Clock.TaskHandle reports;

    /** Narrates {@code fake} through {@code narration}; {@link #start} begins the period reports. */
    public CreateNarrator(FakeCreate fake, Narration narration) {
        this.fake = fake;
        this.narration = narration;
    }

    /** Observes the fake and reports every {@code everyMicros} on {@code clock}. */
    public void start(Clock clock, long everyMicros) {
        fake.observe(this);
        reports = clock.schedulePeriodic(everyMicros, everyMicros, this::report);
    }

    /** Stops the reports. */
    public void stop() {
        fake.observe(null);
        if (reports != null) {
            reports.cancel();
        }
    }

    @Override
    public void modeChanged(OiMode before, OiMode after) {
        narration.say("mode " + name(before) + " -> " + name(after));
    }

    @Override
    public synchronized void driven(int left, int right) {
        drives++;
        leftMmPerS = left;
        rightMmPerS = right;
    }

    @Override
    public synchronized void driveIgnored(OiMode mode) {
        ignored++;
        ignoredIn = mode;
    }

    /** The period's lines: the latest drive command, the ignored ones, the pose if it changed. */
    void report() {
        // The fake's lock is taken before this one when it calls the observer: never the other way round.
        Pose pose = fake.truePose();
        reportCommands();
        narration.sayPose(pose);
    }

    private synchronized void reportCommands() {
        if (drives > 0 && (leftMmPerS != printedLeftMmPerS || rightMmPerS != printedRightMmPerS)) {
            narration.say(String.format(Locale.ROOT, "drive: left %d mm/s, right %d mm/s (%d command%s)",
                    leftMmPerS, rightMmPerS, drives, drives == 1 ? "" : "s"));
            printedLeftMmPerS = leftMmPerS;
            printedRightMmPerS = rightMmPerS;
        }
        drives = 0;
        if (ignored > 0) {
            narration.say(String.format(Locale.ROOT, "%d drive command%s ignored in %s mode (only safe and full mode "
                    + "drive the wheels)", ignored, ignored == 1 ? "" : "s", name(ignoredIn)));
            ignored = 0;
        }
    }

    private static String name(OiMode mode) {
        return mode.name().toLowerCase(Locale.ROOT);
    }
}
