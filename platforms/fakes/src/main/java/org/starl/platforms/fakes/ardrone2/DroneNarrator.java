package org.starl.platforms.fakes.ardrone2;

import java.util.Locale;
import org.starl.platforms.ardrone2.control.FlightState;
import org.starl.platforms.fakes.Narration;
import org.starl.runtime.time.Clock;

/**
 * Tells a person what the fake drone does: the client waking its navdata, each configuration
 * key set, take-off, landing and emergency, the watchdog stepping in, all at once; flight
 * commands (and the hovering or flying they make) at most once a report period: the latest, with
 * how many came (the driver sends one every 30 ms), a hover only when it follows flight; and the
 * pose each period while it moves.
 */
public final class DroneNarrator implements FakeArDrone.Observer {
    private final Narration narration;
    private final FakeArDrone fake;
    private int commands;
    private boolean progressive;
    private float roll;
    private float pitch;
    private float gaz;
    private float yaw;
    /** The last command told was hover: more hovering is not told again. */
    private boolean hoverTold;
    private volatile Clock.TaskHandle reports;

    /** Narrates {@code fake} through {@code narration}; {@link #start} begins the period reports. */
    public DroneNarrator(FakeArDrone fake, Narration narration) {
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
    public void flightStateChanged(FlightState before, FlightState after) {
        if (inTheAir(before) && inTheAir(after)) {
            // Flying and hovering follow every command: the command lines tell them.
            return;
        }
        narration.say("flight " + name(before) + " -> " + name(after));
    }

    @Override
    public void navdataWoken() {
        narration.say("a client woke the navdata: sending it navdata");
    }

    @Override
    public void configured(String key, String value) {
        narration.say("config " + key + " = " + value);
    }

    @Override
    public void watchdog(boolean landing) {
        if (fake.commandsAccepted() == 0) {
            // No client yet: the drone is waiting, not losing one.
            return;
        }
        narration.say(landing ? "no AT command for 5 s: landing" : "no AT command for 2 s: hovering");
    }

    @Override
    public synchronized void commanded(boolean isProgressive, float newRoll, float newPitch, float newGaz,
                                       float newYaw) {
        commands++;
        progressive = isProgressive;
        roll = newRoll;
        pitch = newPitch;
        gaz = newGaz;
        yaw = newYaw;
    }

    /** The period's lines: the latest flight command, the pose if it changed. */
    void report() {
        reportCommands();
        narration.sayPose(fake.truePose());
    }

    private synchronized void reportCommands() {
        if (commands == 0) {
            return;
        }
        String count = String.format(Locale.ROOT, " (%d command%s)", commands, commands == 1 ? "" : "s");
        if (progressive) {
            narration.say(String.format(Locale.ROOT, "fly: roll %+.2f, pitch %+.2f, climb %+.2f, yaw %+.2f of the "
                    + "limits%s", roll, pitch, gaz, yaw, count));
        } else if (!hoverTold) {
            narration.say("hover" + count);
        }
        hoverTold = !progressive;
        commands = 0;
    }

    private static boolean inTheAir(FlightState state) {
        return state == FlightState.FLYING || state == FlightState.HOVERING;
    }

    private static String name(FlightState state) {
        return state.name().toLowerCase(Locale.ROOT).replace('_', ' ');
    }
}
