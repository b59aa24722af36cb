package org.starl.platforms.fakes.create;

import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.net.InetSocketAddress;
import java.util.List;
import java.util.function.Consumer;
import org.starl.platforms.fakes.FeedSender;
import org.starl.platforms.fakes.Narration;
import org.starl.platforms.irobotcreate.CreateModel;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;

/**
 * A fake Create to rehearse {@code starl run} with, in wall time: a pseudo-terminal pair (socat)
 * whose robot end a robot config names as its device, the fake on the other end moving the
 * platform's own model ({@link IRobotCreate#modelSettings()}), a narrator printing what it does,
 * and, if asked, a position feed of its true pose to the robots' feed ports.
 */
public final class CreateRehearsal implements AutoCloseable {
    /** The seed of the model's noise: a rehearsal is repeatable as far as wall time lets it be. */
    static final long NOISE_SEED = 1;

    private final PtyPair pty;
    private final WallClock clock;
    private final FakeCreate fake;
    private final CreateNarrator narrator;
    private final FeedSender feed;
    private final long reportEveryMicros;

    /** What to rehearse with. */
    public record Options(Pose start, String link, List<InetSocketAddress> feedTo, String feedName, long reportEveryMicros) {
    }

    private CreateRehearsal(PtyPair pty, WallClock clock, FakeCreate fake, CreateNarrator narrator, FeedSender feed,
                            long reportEveryMicros) {
        this.pty = pty;
        this.clock = clock;
        this.fake = fake;
        this.narrator = narrator;
        this.feed = feed;
        this.reportEveryMicros = reportEveryMicros;
    }

    /**
     * Starts the narration: from now on {@code out} hears what the fake does (the caller first
     * prints where the fake is, so that comes first).
     */
    public void narrate() {
        narrator.start(clock, reportEveryMicros);
    }

    /**
     * Makes the pseudo-terminals and starts the fake on them; {@code out} gets the narration once {@link #narrate} is called.
     *
     * @throws IOException if socat is missing or fails, or the feed's socket cannot be made
     */
    public static CreateRehearsal start(Options options, Consumer<String> out, Consumer<Throwable> errors)
            throws IOException, InterruptedException {
        if (!PtyPair.socatInstalled()) {
            throw new IOException("socat is not installed, and it makes the pseudo-terminal (apt-get install socat)");
        }
        PtyPair pty = PtyPair.open(options.link());
        WallClock clock = new WallClock("fake-create", errors);
        FakeCreate fake = null;
        FeedSender feed = null;
        try {
            CreateModel model = new CreateModel(new IRobotCreate().modelSettings(), options.start());
            fake = new FakeCreate(clock, model, RandomSource.seeded(NOISE_SEED), new FileInputStream(pty.fakeEnd),
                    new FileOutputStream(pty.fakeEnd));
            FakeCreate started = fake;
            if (!options.feedTo().isEmpty()) {
                feed = new FeedSender(options.feedTo(), options.feedName(), started::truePose);
            }
            CreateNarrator narrator = new CreateNarrator(fake, new Narration(clock, out));
            fake.startReader("fake-create-reader");
            fake.start();
            if (feed != null) {
                feed.start(clock);
            }
            return new CreateRehearsal(pty, clock, fake, narrator, feed, options.reportEveryMicros());
        } catch (IOException | RuntimeException e) {
            if (feed != null) {
                feed.close();
            }
            if (fake != null) {
                fake.close();
            }
            clock.close();
            pty.close();
            throw e;
        }
    }

    /** The device a robot config names: the link if one was asked for, else the robot's pseudo-terminal. */
    public String robotDevice() {
        return pty.robotEnd;
    }

    /** The fake itself, to look at its state. */
    public FakeCreate fake() {
        return fake;
    }

    /** What went wrong with the line, or null: socat ended (the pseudo-terminals are gone), or reading or writing failed. */
    public String problem() {
        if (!pty.socat.isAlive()) {
            return "socat ended (exit code " + pty.socat.exitValue() + "): the pseudo-terminal is gone";
        }
        IOException error = fake.ioError();
        return error == null ? null : "the pseudo-terminal failed: " + error.getMessage();
    }

    /** Fixes sent to the feed so far (0 without a feed). */
    public long fixesSent() {
        return feed == null ? 0 : feed.sent();
    }

    /** Stops the feed, the narrator and the fake, and ends socat (which removes the link). */
    @Override
    public void close() throws InterruptedException {
        if (feed != null) {
            feed.close();
        }
        narrator.stop();
        fake.close();
        clock.close();
        pty.close();
    }
}
