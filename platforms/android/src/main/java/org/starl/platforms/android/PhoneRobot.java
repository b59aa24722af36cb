package org.starl.platforms.android;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.util.function.Consumer;
import org.starl.platforms.irobotcreate.CreateLink;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.RobotHost;
import org.starl.runtime.RobotRuntime;
import org.starl.runtime.net.PeersHeard;
import org.starl.runtime.net.UdpConfig;
import org.starl.runtime.net.UdpTransport;
import org.starl.runtime.position.FeedPositionSource;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.time.WallClock;
import org.starl.runtime.trace.TraceSink;

/**
 * An iRobot Create driven from a phone, as configured: the Create on the given streams (the
 * Bluetooth link, a {@link CreateLink}), UDP shared memory to the config's peers and the
 * position feed on its port, wired by a {@link RobotHost}. The program starts at the first
 * position fix; while fixes are stale the controller holds the robot.
 */
public final class PhoneRobot implements AutoCloseable {
    private final WallClock clock;
    private final RobotHost host;

    /**
     * Wires and starts the robot; the program waits for the first fix.
     *
     * @param log receives one line per event worth telling (first fix, fixes lost, failures)
     */
    public PhoneRobot(PhoneConfig config, ProgramFactory program, InputStream fromCreate, OutputStream toCreate,
                      TraceSink trace, Consumer<String> log) throws IOException {
        IRobotCreate platform = new IRobotCreate();
        clock = new WallClock("starl-robot-" + config.id(), e -> log.accept("uncaught " + e));
        CreateLink link = CreateLink.onStreams(fromCreate, toCreate, platform, "the Bluetooth link");
        UdpTransport transport = null;
        FeedPositionSource positions = null;
        try {
            transport = UdpTransport.open(UdpConfig.unicast(config.id(), new InetSocketAddress(config.port()),
                    config.peers()), clock);
            // The phone's config names no team and no senders: the platform's defaults.
            positions = FeedPositionSource.open(FeedPositionSource.Settings.forPlatform(platform.defaults(),
                    new InetSocketAddress(config.feedPort()), config.feedName(), config.staleMicros()), clock);
            host = RobotHost.builder(config.id(), config.peers().size(), platform, clock)
                    .link(link)
                    .positions(positions)
                    .transport(transport)
                    .group(config.groupId(), config.key())
                    .program(program)
                    .world(config.worldMin(), config.worldMax(), config.obstacles())
                    .inputs(config.inputs())
                    .trace(trace)
                    .log(log)
                    .onFailure(log)
                    .build();
        } catch (IOException | RuntimeException e) {
            if (positions != null) {
                positions.close();
            }
            if (transport != null) {
                transport.close();
            }
            clock.close();
            link.close();
            throw e;
        }
        clock.execute(host::start);
    }

    /** The robot's stack. */
    public RobotRuntime runtime() {
        return host.runtime();
    }

    /** When each peer was last heard from. */
    public PeersHeard peersHeard() {
        return host.peersHeard();
    }

    /** The robot's clock: its time, and the one thread that may touch the stack ({@link WallClock#execute}). */
    public WallClock clock() {
        return clock;
    }

    /** Stops the robot for good: program and controller halt, wheels stop, the Create goes passive. */
    @Override
    public void close() {
        try {
            host.stop("the phone stopped it");
            host.close();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
