package org.starl.platforms.fakes;

import java.util.Locale;
import java.util.function.Consumer;
import org.starl.runtime.geom.Angles;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.time.Clock;

/**
 * The lines a fake robot prints for the person watching it: each stamped with the seconds since
 * the fake started, by its own clock. The narrators of the fakes write through it.
 */
public final class Narration {
    /** A pose that moved less than this since the last pose line is not printed again, mm. */
    static final double POSE_STEP_MM = 5;
    /** ... nor one that turned less than this, radians (1°). */
    static final double POSE_STEP_RAD = Math.toRadians(1);

    private final Clock clock;
    private final Consumer<String> out;
    private final long startMicros;
    private Pose lastPose;

    /** Lines to {@code out}, timed by {@code clock} from now. */
    public Narration(Clock clock, Consumer<String> out) {
        this.clock = clock;
        this.out = out;
        this.startMicros = clock.nowMicros();
    }

    /** Prints {@code text}, stamped with the time since the start. */
    public synchronized void say(String text) {
        out.accept(String.format(Locale.ROOT, "%8.1f s  %s", (clock.nowMicros() - startMicros) / 1e6, text));
    }

    /**
     * Prints the robot's pose if it moved or turned since the pose last printed (the first
     * always is), so a robot at rest is not reported over and over.
     */
    public synchronized void sayPose(Pose pose) {
        if (lastPose != null && lastPose.position().distance(pose.position()) < POSE_STEP_MM
                && Math.abs(Angles.wrapRad(pose.yawRad() - lastPose.yawRad())) < POSE_STEP_RAD) {
            return;
        }
        lastPose = pose;
        say("pose " + format(pose));
    }

    /** {@code x 1200 y 830 z 0 mm, heading 90°}: whole millimetres, degrees counter-clockwise from +x. */
    public static String format(Pose pose) {
        return String.format(Locale.ROOT, "x %.0f y %.0f z %.0f mm, heading %.0f°", pose.position().x(),
                pose.position().y(), pose.position().z(), Math.toDegrees(pose.yawRad()));
    }
}
