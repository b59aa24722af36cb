package org.starl.platforms.fakes.ardrone2;

import java.io.IOException;
import java.net.BindException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.DroneModel;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.platforms.ardrone2.driver.AtCommand;
import org.starl.platforms.ardrone2.driver.DatagramPort;
import org.starl.platforms.ardrone2.driver.Navdata;
import org.starl.platforms.ardrone2.driver.NavdataCodec;
import org.starl.platforms.ardrone2.driver.NavdataDemo;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.platform.Disturbance;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;

/**
 * A drone without hardware: speaks the AR.Drone protocol from the drone's side over two
 * {@link DatagramPort}s (UDP, or in memory), and flies a {@link DroneModel}.
 *
 * <ul>
 *   <li>AT commands: sequence numbers as the drone checks them (a number not above the last
 *       is ignored, 1 restarts the count); {@code REF} take-off and land on the edges of bit 9,
 *       emergency on the rising edge of bit 8; {@code PCMD} hover or fly; {@code FTRIM};
 *       {@code CONFIG} sets state bit 6 until {@code CTRL=5,0}; {@code COMWDG}.</li>
 *   <li>Navdata: after the client's wake-up packet, bootstrap packets (no options but the
 *       checksum) until {@code general:navdata_demo} is {@code TRUE}, then demo packets from
 *       the model, every {@link #NAVDATA_PERIOD_MICROS} (about 15 Hz, as in demo mode).</li>
 *   <li>Watchdog: no command for {@link #HOVER_AFTER_MICROS}: it hovers and reports com lost
 *       (bits 13 and 30); none for {@link #LAND_AFTER_MICROS}: it lands.</li>
 * </ul>
 * Runs on its own {@link Clock}; the getters may be read from any thread. An {@link Observer}
 * hears of what it does.
 *
 * <p>Its length is one concept, the drone's side of the AR.Drone protocol (commands,
 * navdata, watchdog); the parsing of AT text and the UDP port are apart.
 */
public final class FakeArDrone implements AutoCloseable {
    /** Hears what the fake drone does, on its clock's thread: it must return quickly. */
    public interface Observer {
        /** The model's flight state went from {@code before} to {@code after} (take-off, landing, emergency). */
        default void flightStateChanged(FlightState before, FlightState after) {
        }

        /** A client woke the navdata channel: navdata goes to it from now on. */
        default void navdataWoken() {
        }

        /** The client set a configuration key. */
        default void configured(String key, String value) {
        }

        /**
         * A {@code PCMD} was taken: hover if {@code progressive} is false, else fly with these
         * fractions of the limits, each in -1..1 (roll right, pitch nose down, climb, yaw right).
         */
        default void commanded(boolean progressive, float roll, float pitch, float gaz, float yaw) {
        }

        /** No AT command came for {@link #HOVER_AFTER_MICROS} ({@code landing} false: it hovers) or {@link #LAND_AFTER_MICROS} (it lands). */
        default void watchdog(boolean landing) {
        }
    }

    private static final Observer NOBODY = new Observer() { };

    /** Physics step, and how often AT datagrams are read. */
    public static final long PHYSICS_PERIOD_MICROS = 10_000;
    /** Navdata cadence. */
    public static final long NAVDATA_PERIOD_MICROS = 65_000;
    /** No command for this long: hover. */
    public static final long HOVER_AFTER_MICROS = 2_000_000;
    /** No command for this long: land. */
    public static final long LAND_AFTER_MICROS = 5_000_000;
    /** Navdata packets remembered for {@link #sentNavdata(long)}. */
    static final int REMEMBERED_PACKETS = 1024;

    private final Clock clock;
    private final DatagramPort at;
    private final DatagramPort navdataPort;
    private final DroneModel model;
    private final RandomSource noise;
    private final AtParser parser = new AtParser();
    private final byte[] buffer = new byte[4096];
    private final Map<Long, Navdata> sent = new ConcurrentHashMap<>();
    private final Map<String, String> configuration = new ConcurrentHashMap<>();

    private Clock.TaskHandle physics;
    private Clock.TaskHandle telemetry;
    private long lastSequence;
    private long lastCommandMicros;
    private boolean previousTakeOffBit;
    private boolean previousEmergencyBit;
    private boolean navdataAwake;
    private boolean ack;
    private boolean comLost;
    private boolean watchdogHovered;
    private boolean watchdogLanded;
    private long navdataSequence;
    private volatile boolean demoMode;
    private volatile Disturbance wind = Disturbance.NONE;
    private volatile Observer observer = NOBODY;
    private volatile Pose truePose;
    private volatile FlightState trueState;
    private volatile long commandsAccepted;
    private volatile long staleCommands;
    private volatile long flatTrims;
    private volatile long watchdogHovers;
    private volatile long watchdogLandings;

    /**
     * A fake flying {@code model}, reading AT commands from {@code at} and sending navdata on
     * {@code navdata} (to whoever woke it).
     */
    public FakeArDrone(Clock clock, DatagramPort at, DatagramPort navdata, DroneModel model, RandomSource noise) {
        this.clock = clock;
        this.at = at;
        this.navdataPort = navdata;
        this.model = model;
        this.noise = noise;
        this.truePose = model.pose();
        this.trueState = model.flightState();
    }

    /** A fake on 127.0.0.1, on two free ports ({@link #atPort()}, {@link #navdataPort()}). */
    public static FakeArDrone onLoopback(Clock clock, DroneModel model, RandomSource noise) throws IOException {
        return listening(clock, model, noise, InetAddress.getLoopbackAddress(), 0, 0);
    }

    /**
     * A fake listening on {@code address}, its AT commands on {@code atPort} and navdata on
     * {@code navdataPort} (0 for a free port).
     *
     * @throws java.net.BindException if a port is taken
     */
    public static FakeArDrone listening(Clock clock, DroneModel model, RandomSource noise, InetAddress address,
                                        int atPort, int navdataPort) throws IOException {
        AnsweringUdpPort at = bind("AT commands", new InetSocketAddress(address, atPort));
        try {
            AnsweringUdpPort navdata = bind("navdata", new InetSocketAddress(address, navdataPort));
            return new FakeArDrone(clock, at, navdata, model, noise);
        } catch (IOException | RuntimeException e) {
            at.close();
            throw e;
        }
    }

    /** Binds {@code local}; a port that is taken is refused naming the channel and the address. */
    private static AnsweringUdpPort bind(String channel, InetSocketAddress local) throws IOException {
        try {
            return AnsweringUdpPort.bind(local);
        } catch (BindException e) {
            BindException named = new BindException("UDP " + local.getAddress().getHostAddress() + ":" + local.getPort()
                    + " (" + channel + "): " + e.getMessage());
            named.initCause(e);
            throw named;
        }
    }

    /** Starts physics, command reading and navdata. */
    public void start() {
        if (physics == null) {
            lastCommandMicros = clock.nowMicros();
            physics = clock.schedulePeriodic(0, PHYSICS_PERIOD_MICROS, this::tick);
            telemetry = clock.schedulePeriodic(NAVDATA_PERIOD_MICROS, NAVDATA_PERIOD_MICROS, this::sendNavdata);
        }
    }

    /** Stops and closes both ports. */
    @Override
    public void close() {
        if (physics != null) {
            physics.cancel();
            telemetry.cancel();
        }
        at.close();
        navdataPort.close();
    }

    /** Tells {@code newObserver} from now on what the drone does (one observer at a time). */
    public void observe(Observer newObserver) {
        observer = newObserver == null ? NOBODY : newObserver;
    }

    /** The wind blowing on the model from now on. */
    public void setWind(Disturbance newWind) {
        wind = newWind;
    }

    // ---- what a motion-capture system and a test can see ---------------------------------------

    /** The model's pose after the latest physics step. */
    public Pose truePose() {
        return truePose;
    }

    /** The model's flight state after the latest physics step. */
    public FlightState trueState() {
        return trueState;
    }

    /** The navdata packet sent with {@code sequence}, or null if not (or no longer) remembered. */
    public Navdata sentNavdata(long sequence) {
        return sent.get(sequence);
    }

    /** True once the client configured demo navdata. */
    public boolean demoMode() {
        return demoMode;
    }

    /** The configuration the client set, key to value. */
    public Map<String, String> configuration() {
        return configuration;
    }

    /** AT commands taken (in sequence). */
    public long commandsAccepted() {
        return commandsAccepted;
    }

    /** AT commands ignored for a sequence number not above the last. */
    public long staleCommands() {
        return staleCommands;
    }

    /** AT commands that did not parse. */
    public long malformedCommands() {
        return parser.malformedCount();
    }

    /** Flat trims done. */
    public long flatTrims() {
        return flatTrims;
    }

    /** Times the watchdog made it hover. */
    public long watchdogHovers() {
        return watchdogHovers;
    }

    /** Times the watchdog made it land. */
    public long watchdogLandings() {
        return watchdogLandings;
    }

    /** The local UDP port of the AT command channel. */
    public int atPort() {
        return at.localPort();
    }

    /** The local UDP port of the navdata channel. */
    public int navdataPort() {
        return navdataPort.localPort();
    }

    // ---- the drone's side of the protocol --------------------------------------------------------

    private void tick() {
        long now = clock.nowMicros();
        readCommands(now);
        readNavdataRequests();
        watchdog(now);
        model.step(PHYSICS_PERIOD_MICROS / 1e6, wind, noise);
        truePose = model.pose();
        FlightState before = trueState;
        trueState = model.flightState();
        if (before != trueState) {
            observer.flightStateChanged(before, trueState);
        }
    }

    private void readCommands(long now) {
        while (true) {
            int length;
            try {
                length = at.poll(buffer);
            } catch (IOException e) {
                return;
            }
            if (length < 0) {
                return;
            }
            for (AtParser.Parsed command : parser.parse(buffer, length)) {
                if (command.sequence() != 1 && command.sequence() <= lastSequence) {
                    staleCommands++;
                    continue;
                }
                lastSequence = command.sequence();
                commandsAccepted++;
                lastCommandMicros = now;
                comLost = false;
                watchdogHovered = false;
                watchdogLanded = false;
                apply(command);
            }
        }
    }

    private void apply(AtParser.Parsed command) {
        switch (command.name()) {
            case "REF" -> ref(command.intArgument(0));
            case "PCMD" -> pcmd(command);
            case "FTRIM" -> {
                if (model.flightState() == FlightState.LANDED) {
                    flatTrims++;
                }
            }
            case "CONFIG" -> {
                if (command.arguments().size() == 2) {
                    String key = command.arguments().get(0);
                    String value = command.arguments().get(1);
                    configuration.put(key, value);
                    observer.configured(key, value);
                    if (key.equals("general:navdata_demo")) {
                        demoMode = value.equalsIgnoreCase("TRUE");
                    }
                    ack = true;
                }
            }
            case "CTRL" -> {
                Integer mode = command.intArgument(0);
                if (mode != null && mode == AtCommand.CTRL_ACK_CONTROL_MODE) {
                    ack = false;
                }
            }
            case "COMWDG" -> comLost = false;
            default -> {
                // Commands the fake does not model (LED, ANIM, CALIB, ...) are taken and ignored.
            }
        }
    }

    private void ref(Integer bits) {
        if (bits == null) {
            return;
        }
        boolean emergency = (bits & AtCommand.REF_EMERGENCY_BIT) != 0;
        boolean takeOff = (bits & AtCommand.REF_TAKE_OFF_BIT) != 0;
        if (emergency && !previousEmergencyBit) {
            if (model.flightState() == FlightState.EMERGENCY) {
                model.resetEmergency();
            } else {
                model.cutMotors();
            }
        }
        if (takeOff && !previousTakeOffBit) {
            model.takeOff();
        } else if (!takeOff && previousTakeOffBit) {
            model.land();
        }
        previousEmergencyBit = emergency;
        previousTakeOffBit = takeOff;
    }

    private void pcmd(AtParser.Parsed command) {
        Integer flag = command.intArgument(0);
        Float roll = command.floatArgument(1);
        Float pitch = command.floatArgument(2);
        Float gaz = command.floatArgument(3);
        Float yaw = command.floatArgument(4);
        if (flag == null || roll == null || pitch == null || gaz == null || yaw == null) {
            return;
        }
        observer.commanded(flag != 0, roll, pitch, gaz, yaw);
        if (flag == 0) {
            model.hover();
            return;
        }
        DroneLimits limits = model.limits();
        model.setRoll(roll * limits.maxTiltRad());
        model.setPitch(pitch * limits.maxTiltRad());
        model.setGaz(gaz * limits.maxVerticalSpeedMmPerS());
        model.setYawSpeed(-yaw * limits.maxYawRateRadPerS());
    }

    private void readNavdataRequests() {
        while (true) {
            int length;
            try {
                length = navdataPort.poll(buffer);
            } catch (IOException e) {
                return;
            }
            if (length < 0) {
                return;
            }
            // Whatever arrives on 5554 (the SDK sends 01 00 00 00) asks for navdata; the port now knows where to.
            if (!navdataAwake) {
                observer.navdataWoken();
            }
            navdataAwake = true;
        }
    }

    private void watchdog(long now) {
        long silent = now - lastCommandMicros;
        if (silent > HOVER_AFTER_MICROS) {
            comLost = true;
            if (!watchdogHovered) {
                watchdogHovered = true;
                watchdogHovers++;
                model.hover();
                observer.watchdog(false);
            }
        }
        if (silent > LAND_AFTER_MICROS && !watchdogLanded) {
            watchdogLanded = true;
            if (model.flightState() != FlightState.LANDED && model.flightState() != FlightState.EMERGENCY) {
                watchdogLandings++;
                model.land();
                observer.watchdog(true);
            }
        }
    }

    private void sendNavdata() {
        if (!navdataAwake) {
            return;
        }
        navdataSequence++;
        Navdata navdata = new Navdata(stateBits(), navdataSequence, 0, demoMode ? demo() : null);
        byte[] packet = NavdataCodec.encode(navdata);
        sent.put(navdataSequence, navdata);
        sent.remove(navdataSequence - REMEMBERED_PACKETS);
        try {
            navdataPort.send(packet, packet.length);
        } catch (IOException e) {
            // A lost packet, as on Wi-Fi.
        }
    }

    private int stateBits() {
        FlightState state = model.flightState();
        int bits = 0;
        if (state != FlightState.LANDED && state != FlightState.EMERGENCY) {
            bits |= Navdata.FLYING_BIT;
        }
        if (ack) {
            bits |= Navdata.COMMAND_ACK_BIT;
        }
        bits |= demoMode ? Navdata.DEMO_MODE_BIT : Navdata.BOOTSTRAP_BIT;
        if (comLost) {
            bits |= Navdata.COM_LOST_BIT | Navdata.COM_WATCHDOG_BIT;
        }
        if (state == FlightState.EMERGENCY) {
            bits |= Navdata.EMERGENCY_BIT;
        }
        return bits;
    }

    private NavdataDemo demo() {
        Pose pose = model.pose();
        double yaw = pose.yawRad();
        double vx = model.velocityXMmPerS();
        double vy = model.velocityYMmPerS();
        float forward = (float) (vx * Math.cos(yaw) + vy * Math.sin(yaw));
        float right = (float) (vx * Math.sin(yaw) - vy * Math.cos(yaw));
        return new NavdataDemo(model.flightState().navdataCode() << 16, 90,
                (float) (Math.toDegrees(model.pitchRad()) * 1000), (float) (Math.toDegrees(model.rollRad()) * 1000),
                (float) (-Math.toDegrees(yaw) * 1000), (int) Math.round(model.altitudeMm()), forward, right,
                (float) model.velocityZMmPerS());
    }
}
