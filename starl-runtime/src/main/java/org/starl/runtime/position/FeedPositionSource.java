package org.starl.runtime.position;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import org.starl.runtime.avoid.NeighbourSource;
import org.starl.runtime.platform.PlatformParameters;
import org.starl.runtime.time.Clock;

/**
 * A real robot's positions: the localisation server's UDP feed ({@link PositionFeed}), the
 * robot's own fixes judged by a {@link PlausibleTrack} and watched by a
 * {@link PositionWatchdog}, every other body's kept as a neighbour ({@link FeedNeighbours}).
 * The robot is told a plausible fix of itself as it comes; that its position is known at the
 * first one, and again when fixes come back; that it is lost when no fix came for the stale
 * time, or when {@value PositionWatchdog#DISTRUST_AFTER} implausible ones came within it (the
 * feed is not trusted). Fixes that arrive before the robot is connected are dropped: nothing
 * may act on them yet.
 */
public final class FeedPositionSource implements PositionSource {

    /**
     * How the feed is read.
     *
     * @param address      where the feed's datagrams arrive
     * @param name         this robot's name in the feed
     * @param senders      whose datagrams are believed
     * @param staleMicros  how old the last fix may be before the robot's position counts as lost;
     *                     also how long another body's last fix counts
     * @param team         the feed name of each robot of the team, with its id (may be empty)
     * @param bodyRadiusMm the radius assumed for every other body, mm
     * @param ownFixes     how far this robot (and the team's robots) can move between fixes
     * @param otherFixes   how far any other body can move between fixes
     */
    public record Settings(InetSocketAddress address, String name, SourceFilter senders, long staleMicros,
                           Map<String, Integer> team, double bodyRadiusMm, FixPlausibility ownFixes,
                           FixPlausibility otherFixes) {
        /** Copies {@code team}. */
        public Settings {
            team = Collections.unmodifiableMap(new LinkedHashMap<>(team));
        }

        /**
         * A feed believed from any sender, naming no team, every other body assumed of the
         * platform's radius and avoided as one that does not avoid, fixes judged by the
         * platform's defaults ({@link FixPlausibility#forPlatform}).
         */
        public static Settings forPlatform(PlatformParameters parameters, InetSocketAddress address, String name,
                                           long staleMicros) {
            FixPlausibility plausibility = FixPlausibility.forPlatform(parameters, staleMicros);
            return new Settings(address, name, SourceFilter.ANY, staleMicros, new LinkedHashMap<>(),
                    parameters.radiusMm(), plausibility, plausibility.forOtherBodies());
        }
    }

    private final Clock clock;
    private final PlausibleTrack ownTrack;
    private final FeedNeighbours neighbours;
    private final PositionWatchdog watchdog;
    private final PositionFeed feed;
    private volatile Robot robot;
    /** A failure of the feed before the robot was connected, told at {@link #connect}. */
    private volatile String earlyFailure;

    private FeedPositionSource(Settings settings, Clock clock) throws IOException {
        this.clock = clock;
        ownTrack = new PlausibleTrack(settings.ownFixes());
        neighbours = new FeedNeighbours(settings.team(), settings.bodyRadiusMm(), settings.staleMicros(), clock,
                settings.ownFixes(), settings.otherFixes());
        long staleMs = settings.staleMicros() / 1000;
        watchdog = new PositionWatchdog(clock, settings.staleMicros(), new PositionWatchdog.Listener() {
            @Override
            public void stale() {
                robot.lost("no position fix for " + staleMs + " ms");
            }

            @Override
            public void distrusted() {
                robot.lost(PositionWatchdog.DISTRUST_AFTER + " implausible position fixes within " + staleMs
                        + " ms: the feed is not trusted");
            }

            @Override
            public void fresh() {
                robot.known();
            }
        });
        feed = PositionFeed.open(settings.address(), settings.name(), settings.senders(), clock, this::ownFix,
                neighbours::fixed, e -> failed("the position feed failed: " + e.getMessage()));
    }

    /**
     * Binds the feed's address and starts receiving, on {@code clock} (the robot's).
     *
     * @throws IOException if the address cannot be bound
     */
    public static FeedPositionSource open(Settings settings, Clock clock) throws IOException {
        return new FeedPositionSource(settings, clock);
    }

    private void ownFix(PositionFix fix) {
        if (robot == null) {
            return;
        }
        if (!ownTrack.offer(fix.position(), clock.nowMicros()).accepted()) {
            watchdog.implausible();
            return;
        }
        robot.fixed(fix.position(), fix.yawRad());
        watchdog.fixed();
    }

    private void failed(String reason) {
        Robot told = robot;
        if (told == null) {
            earlyFailure = reason;
        } else {
            told.failed(reason);
        }
    }

    @Override
    public NeighbourSource neighbours() {
        return neighbours;
    }

    @Override
    public void connect(Robot robot) {
        this.robot = robot;
        String failure = earlyFailure;
        if (failure != null) {
            robot.failed(failure);
        }
    }

    @Override
    public void start() {
        watchdog.start();
    }

    @Override
    public void stop() {
        watchdog.stop();
    }

    @Override
    public void close() {
        feed.close();
    }

    /** The address the feed is bound to. */
    public InetSocketAddress localAddress() {
        return feed.localAddress();
    }

    /** True once a fix of the robot was accepted. On the clock, or once it has stopped. */
    public boolean hasFix() {
        return ownTrack.hasFix();
    }

    /** When the robot's last fix was accepted, clock time (only if {@link #hasFix()}). */
    public long lastFixMicros() {
        return ownTrack.lastMicros();
    }

    /** Feed lines that were not a fix. */
    public long malformedLines() {
        return feed.malformed();
    }

    /** Feed datagrams dropped unread: their sender is not believed. */
    public long foreignDatagrams() {
        return feed.foreign();
    }

    /** Fixes of the robot dropped as implausible. */
    public long implausibleOwnFixes() {
        return ownTrack.implausible();
    }

    /** Fixes of other bodies dropped as implausible. */
    public long implausibleNeighbourFixes() {
        return neighbours.implausible();
    }

    /** Fixes of new bodies ignored because the neighbour table was full. */
    public long ignoredBodies() {
        return neighbours.ignoredBodies();
    }
}
