package org.starl.platforms.fakes.ardrone2;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.List;
import java.util.function.Consumer;
import org.starl.platforms.ardrone2.ArDrone2;
import org.starl.platforms.ardrone2.DroneModel;
import org.starl.platforms.fakes.FeedSender;
import org.starl.platforms.fakes.Narration;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.WallClock;

/**
 * A fake AR.Drone 2.0 to rehearse {@code starl run} with, in wall time: listening for AT commands
 * and navdata requests on an address and two ports of this machine, flying the platform's own
 * model ({@link ArDrone2#newPlant}), a narrator printing what it does, and, if asked, a position
 * feed of its true pose to the robot's feed port.
 */
public final class DroneRehearsal implements AutoCloseable {
    /** The seed of the model's noise. */
    static final long NOISE_SEED = 1;

    private final WallClock clock;
    private final FakeArDrone fake;
    private final DroneNarrator narrator;
    private final FeedSender feed;
    private final long reportEveryMicros;

    /** What to rehearse with: where to listen, where the drone starts, the feed, how often to report. */
    public record Options(InetAddress address, int atPort, int navdataPort, Pose start, List<InetSocketAddress> feedTo,
                          String feedName, long reportEveryMicros) {
    }

    private DroneRehearsal(WallClock clock, FakeArDrone fake, DroneNarrator narrator, FeedSender feed,
                           long reportEveryMicros) {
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
     * Binds the ports and starts the fake; {@code out} gets the narration once {@link #narrate} is called.
     *
     * @throws java.net.BindException if a port is taken or the address is not this machine's
     * @throws IOException if a socket cannot be made
     */
    public static DroneRehearsal start(Options options, Consumer<String> out, Consumer<Throwable> errors)
            throws IOException {
        ArDrone2 platform = new ArDrone2();
        DroneModel model = (DroneModel) platform.newPlant(platform.defaults(), options.start());
        WallClock clock = new WallClock("fake-ardrone2", errors);
        FakeArDrone fake = null;
        FeedSender feed = null;
        try {
            fake = FakeArDrone.listening(clock, model, RandomSource.seeded(NOISE_SEED), options.address(),
                    options.atPort(), options.navdataPort());
            FakeArDrone started = fake;
            if (!options.feedTo().isEmpty()) {
                feed = new FeedSender(options.feedTo(), options.feedName(), started::truePose);
            }
            DroneNarrator narrator = new DroneNarrator(fake, new Narration(clock, out));
            fake.start();
            if (feed != null) {
                feed.start(clock);
            }
            return new DroneRehearsal(clock, fake, narrator, feed, options.reportEveryMicros());
        } catch (IOException | RuntimeException e) {
            if (feed != null) {
                feed.close();
            }
            if (fake != null) {
                fake.close();
            }
            clock.close();
            throw e;
        }
    }

    /** The fake itself, to look at its state and its ports. */
    public FakeArDrone fake() {
        return fake;
    }

    /** Fixes sent to the feed so far (0 without a feed). */
    public long fixesSent() {
        return feed == null ? 0 : feed.sent();
    }

    /** Stops the feed, the narrator and the fake, and closes its ports. */
    @Override
    public void close() {
        if (feed != null) {
            feed.close();
        }
        narrator.stop();
        fake.close();
        clock.close();
    }
}
