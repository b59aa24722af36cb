package org.starl.platforms.ardrone2.driver;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import org.starl.platforms.ardrone2.control.DroneControl;
import org.starl.platforms.ardrone2.control.DroneLimits;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.runtime.time.Clock;

/**
 * The real AR.Drone 2.0 behind {@link DroneControl}: AT commands out (UDP 5556), navdata in
 * (UDP 5554), on the robot's {@link Clock}.
 *
 * <p>Every {@link #SEND_PERIOD_MICROS} one task drains the navdata received, moves the
 * configuration handshake on, and sends one datagram: {@code REF} with the take-off bit as
 * wanted, {@code PCMD} with the current set-points (or hover), and any one-shot commands
 * ({@code FTRIM} before a take-off, {@code CONFIG}, {@code CTRL}, {@code COMWDG} when the
 * drone reports its watchdog). So commands are never more than 30 ms apart, well inside the
 * drone's 2 s watchdog.
 *
 * <p>Navdata: the driver wakes it with {@code 01 00 00 00} (again after a second of
 * silence); the drone answers in bootstrap mode; the driver then sends
 * {@code CONFIG "general:navdata_demo","TRUE"} and the flight limits, one at a time, each
 * acknowledged by state bit 6 and then {@code CTRL=5,0} (which clears the bit). Corrupt
 * packets are counted by the {@link NavdataCodec}; packets older than the newest accepted are
 * dropped and counted.
 *
 * <p>The {@link DroneControl} methods, {@link #start()} and {@link #close()} must be called
 * on the clock's task thread; the getters may be called from any thread.
 */
public final class ArDroneDriver implements DroneControl, AutoCloseable {
    /** The drone's address on its own Wi-Fi network. */
    public static final String DRONE_HOST = "192.168.1.1";
    /** AT commands, UDP. */
    public static final int AT_PORT = 5556;
    /** Navdata, UDP. */
    public static final int NAVDATA_PORT = 5554;
    /** Control (configuration file), TCP; not used by this driver. */
    public static final int CONTROL_PORT = 5559;
    /** The command cadence. */
    public static final long SEND_PERIOD_MICROS = 30_000;
    /** The drone's watchdog: commands must never be further apart. */
    public static final long WATCHDOG_MICROS = 2_000_000;
    /** Navdata silent this long: wake it again. */
    static final long NAVDATA_SILENCE_MICROS = 1_000_000;
    /** A configuration not acknowledged within this is sent again. */
    static final long CONFIG_TIMEOUT_MICROS = 1_000_000;
    /** The emergency bit is sent for at most this many cycles while waiting for the state to flip. */
    static final int EMERGENCY_CYCLES = 10;
    static final byte[] NAVDATA_WAKE_UP = {1, 0, 0, 0};

    private final Clock clock;
    private final DatagramPort at;
    private final DatagramPort navdataPort;
    private final DroneLimits limits;
    private final NavdataCodec codec = new NavdataCodec();
    private final AtSequencer sequencer = new AtSequencer();
    private final byte[] buffer = new byte[4096];
    private final Deque<AtCommand> oneShots = new ArrayDeque<>();
    private final Deque<AtCommand> configs = new ArrayDeque<>();

    private Clock.TaskHandle task;
    private boolean takeOffBit;
    private int emergencyCyclesLeft;
    private boolean emergencyAtRequest;
    private int pcmdFlag;
    private float rollFraction;
    private float pitchFraction;
    private float gazFraction;
    private float yawFraction;
    private AtCommand configInFlight;
    private boolean waitingForAckClear;
    private long configSentMicros;
    private long lastNavdataMicros = -1;
    private long lastWakeUpMicros = -1;
    private volatile Navdata latest;
    private volatile long datagramsSent;
    private volatile long outOfOrder;
    private volatile long ioErrors;
    private volatile long configsAcknowledged;
    private volatile long longestGapMicros;
    private long lastSendMicros = -1;

    /**
     * A driver over two ports: {@code at} to the drone's 5556, {@code navdata} to and from its 5554.
     *
     * @param limits the flight limits; a full-scale PCMD argument means these, and the driver
     *               configures the drone with them
     */
    public ArDroneDriver(Clock clock, DatagramPort at, DatagramPort navdata, DroneLimits limits) {
        this.clock = clock;
        this.at = at;
        this.navdataPort = navdata;
        this.limits = limits;
        configs.add(AtCommand.config("general:navdata_demo", "TRUE"));
        configs.add(AtCommand.config("control:euler_angle_max", AtCommand.configFloat(limits.maxTiltRad())));
        configs.add(AtCommand.config("control:control_vz_max", AtCommand.configFloat(limits.maxVerticalSpeedMmPerS())));
        configs.add(AtCommand.config("control:control_yaw", AtCommand.configFloat(limits.maxYawRateRadPerS())));
    }

    /**
     * A driver for the drone at {@code host} on its standard ports, binding the local navdata
     * port 5554 as the SDK does ({@code localNavdataPort} 0 binds any free port).
     */
    public static ArDroneDriver connect(Clock clock, String host, int localNavdataPort, DroneLimits limits)
            throws IOException {
        InetAddress drone = InetAddress.getByName(host);
        UdpDatagramPort atPort = UdpDatagramPort.to(new InetSocketAddress(0), new InetSocketAddress(drone, AT_PORT));
        try {
            UdpDatagramPort navPort = UdpDatagramPort.to(new InetSocketAddress(localNavdataPort),
                    new InetSocketAddress(drone, NAVDATA_PORT));
            return new ArDroneDriver(clock, atPort, navPort, limits);
        } catch (IOException | RuntimeException e) {
            atPort.close();
            throw e;
        }
    }

    /** Starts the 30 ms command cycle. */
    public void start() {
        if (task == null) {
            task = clock.schedulePeriodic(0, SEND_PERIOD_MICROS, this::cycle);
        }
    }

    /** Stops the command cycle and closes both ports. The drone's watchdog takes over. */
    @Override
    public void close() {
        if (task != null) {
            task.cancel();
        }
        at.close();
        navdataPort.close();
    }

    // ---- DroneControl -----------------------------------------------------------------------

    @Override
    public void takeOff() {
        if (!takeOffBit && flightState() == FlightState.LANDED) {
            oneShots.add(AtCommand.flatTrim());
        }
        takeOffBit = true;
    }

    @Override
    public void land() {
        takeOffBit = false;
        hover();
    }

    @Override
    public void hover() {
        pcmdFlag = 0;
        rollFraction = 0;
        pitchFraction = 0;
        gazFraction = 0;
        yawFraction = 0;
    }

    @Override
    public void setYawSpeed(double yawRateRadPerS) {
        pcmdFlag = 1;
        // PCMD's yaw is clockwise positive; StarL's yaw counter-clockwise.
        yawFraction = fraction(-yawRateRadPerS, limits.maxYawRateRadPerS());
    }

    @Override
    public void setPitch(double pitchRad) {
        pcmdFlag = 1;
        pitchFraction = fraction(pitchRad, limits.maxTiltRad());
    }

    @Override
    public void setRoll(double rollRad) {
        pcmdFlag = 1;
        rollFraction = fraction(rollRad, limits.maxTiltRad());
    }

    @Override
    public void setGaz(double verticalSpeedMmPerS) {
        pcmdFlag = 1;
        gazFraction = fraction(verticalSpeedMmPerS, limits.maxVerticalSpeedMmPerS());
    }

    /**
     * The flight state the drone last reported; {@link FlightState#LANDED} before any navdata.
     * In bootstrap mode (no demo option) only landed, flying and emergency can be told apart.
     */
    @Override
    public FlightState flightState() {
        Navdata navdata = latest;
        if (navdata == null) {
            return FlightState.LANDED;
        }
        boolean airborne = navdata.has(Navdata.FLYING_BIT);
        boolean emergency = navdata.has(Navdata.EMERGENCY_BIT);
        if (navdata.demo() == null) {
            return emergency ? FlightState.EMERGENCY : airborne ? FlightState.FLYING : FlightState.LANDED;
        }
        return FlightState.fromNavdata(navdata.demo().majorState(), airborne, emergency);
    }

    @Override
    public DroneLimits limits() {
        return limits;
    }

    /** Toggles the emergency state: cuts the motors in flight, or resets an emergency on the ground. */
    public void toggleEmergency() {
        Navdata navdata = latest;
        emergencyAtRequest = navdata != null && navdata.has(Navdata.EMERGENCY_BIT);
        emergencyCyclesLeft = EMERGENCY_CYCLES;
    }

    // ---- readings -------------------------------------------------------------------------------

    /** The newest navdata accepted, or null. */
    public Navdata latestNavdata() {
        return latest;
    }

    /** The navdata decoder, with its counts of rejected packets. Read on the clock's thread. */
    public NavdataCodec codec() {
        return codec;
    }

    /** Navdata packets dropped because they were older than the newest accepted. */
    public long outOfOrderCount() {
        return outOfOrder;
    }

    /** Datagrams of AT commands sent. */
    public long datagramsSent() {
        return datagramsSent;
    }

    /** Configuration settings the drone acknowledged. */
    public long configsAcknowledged() {
        return configsAcknowledged;
    }

    /** True once every configuration setting was acknowledged. */
    public boolean configured() {
        return configsAcknowledged == 4;
    }

    /** Send or receive errors so far. */
    public long ioErrorCount() {
        return ioErrors;
    }

    /** The longest time between two command datagrams so far, µs (the watchdog allows 2 s). */
    public long longestGapMicros() {
        return longestGapMicros;
    }

    // ---- the cycle --------------------------------------------------------------------------------

    private void cycle() {
        long now = clock.nowMicros();
        receiveNavdata(now);
        wakeNavdataIfSilent(now);
        List<AtCommand> commands = new ArrayList<>();
        // One-shots first: a flat trim must reach the drone while it is still on the ground.
        while (!oneShots.isEmpty()) {
            commands.add(oneShots.poll());
        }
        commands.add(AtCommand.ref(refBits()));
        configure(now, commands);
        Navdata navdata = latest;
        if (navdata != null && navdata.has(Navdata.COM_WATCHDOG_BIT)) {
            commands.add(AtCommand.comWatchdog());
        }
        commands.add(pcmdFlag == 0 ? AtCommand.hover()
                : AtCommand.pcmd(1, rollFraction, pitchFraction, gazFraction, yawFraction));
        for (byte[] datagram : sequencer.pack(commands)) {
            try {
                at.send(datagram, datagram.length);
                datagramsSent++;
            } catch (IOException e) {
                ioErrors++;
            }
        }
        if (lastSendMicros >= 0) {
            longestGapMicros = Math.max(longestGapMicros, now - lastSendMicros);
        }
        lastSendMicros = now;
    }

    private int refBits() {
        int bits = AtCommand.REF_BASE | (takeOffBit ? AtCommand.REF_TAKE_OFF_BIT : 0);
        if (emergencyCyclesLeft > 0) {
            Navdata navdata = latest;
            boolean flipped = navdata != null && navdata.has(Navdata.EMERGENCY_BIT) != emergencyAtRequest;
            if (flipped) {
                emergencyCyclesLeft = 0;
                // Out of an emergency the drone is on the ground: do not take off again at once.
                takeOffBit = false;
            } else {
                emergencyCyclesLeft--;
                bits |= AtCommand.REF_EMERGENCY_BIT;
            }
        }
        return bits;
    }

    private void receiveNavdata(long now) {
        while (true) {
            int length;
            try {
                length = navdataPort.poll(buffer);
            } catch (IOException e) {
                ioErrors++;
                return;
            }
            if (length < 0) {
                return;
            }
            NavdataCodec.Result result = codec.decode(buffer, length);
            if (result instanceof NavdataCodec.Decoded decoded) {
                accept(decoded.navdata(), now);
            }
        }
    }

    private void accept(Navdata navdata, long now) {
        Navdata previous = latest;
        // Sequence 1 is a drone (re)starting its count; anything else must be newer than what we have.
        if (previous != null && navdata.sequence() <= previous.sequence() && navdata.sequence() != 1) {
            outOfOrder++;
            return;
        }
        latest = navdata;
        lastNavdataMicros = now;
    }

    private void wakeNavdataIfSilent(long now) {
        boolean silent = lastNavdataMicros < 0 || now - lastNavdataMicros > NAVDATA_SILENCE_MICROS;
        boolean wokeRecently = lastWakeUpMicros >= 0 && now - lastWakeUpMicros < NAVDATA_SILENCE_MICROS;
        if (silent && !wokeRecently) {
            try {
                navdataPort.send(NAVDATA_WAKE_UP, NAVDATA_WAKE_UP.length);
            } catch (IOException e) {
                ioErrors++;
            }
            lastWakeUpMicros = now;
        }
    }

    /** The configuration handshake: CONFIG, wait for the ack bit, CTRL=5,0, wait for it to clear, next. */
    private void configure(long now, List<AtCommand> commands) {
        Navdata navdata = latest;
        if (navdata == null) {
            return;
        }
        boolean ack = navdata.has(Navdata.COMMAND_ACK_BIT);
        if (configInFlight == null) {
            if (!configs.isEmpty() && !ack) {
                configInFlight = configs.poll();
                configSentMicros = now;
                commands.add(configInFlight);
            } else if (ack) {
                // A stale acknowledgement (from an earlier session): clear it first.
                commands.add(AtCommand.ctrl(AtCommand.CTRL_ACK_CONTROL_MODE, 0));
            }
            return;
        }
        if (!waitingForAckClear) {
            if (ack) {
                waitingForAckClear = true;
                commands.add(AtCommand.ctrl(AtCommand.CTRL_ACK_CONTROL_MODE, 0));
            } else if (now - configSentMicros > CONFIG_TIMEOUT_MICROS) {
                configSentMicros = now;
                commands.add(configInFlight);
            }
            return;
        }
        if (!ack) {
            waitingForAckClear = false;
            configInFlight = null;
            configsAcknowledged++;
        } else {
            commands.add(AtCommand.ctrl(AtCommand.CTRL_ACK_CONTROL_MODE, 0));
        }
    }

    private static float fraction(double value, double limit) {
        return (float) DroneLimits.clamp(value / limit, 1.0);
    }
}
