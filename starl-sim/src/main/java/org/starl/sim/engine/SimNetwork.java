package org.starl.sim.engine;

import java.util.List;
import java.util.function.IntConsumer;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.net.NetworkConditions;
import org.starl.runtime.net.RadioReach;
import org.starl.runtime.net.SimulatedRadio;
import org.starl.runtime.net.Transport;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.Clock;
import org.starl.sim.scenario.Scenario;

/**
 * The radio of a simulation: the runtime's {@link SimulatedRadio} under the scenario's
 * {@code network} (delay ± jitter, loss, duplication), its reach limited by the world to the
 * radio range when the scenario sets one, with every robot joined from the start. A crashed
 * robot's endpoint is closed: it neither sends nor receives.
 */
final class SimNetwork {
    private final SimulatedRadio radio;
    private final Transport[] endpoints;
    private final boolean[] crashed;

    /** The radio of robots {@code 0..robotClocks.length - 1}, each sending and receiving on its own clock. */
    SimNetwork(Clock worldClock, Clock[] robotClocks, RandomSource random, Scenario.NetworkSpec spec, World world) {
        Double rangeMm = spec.rangeMm();
        radio = rangeMm == null ? new SimulatedRadio(worldClock, random)
                : new SimulatedRadio(worldClock, random, new RadioRange(world, rangeMm));
        radio.setConditions(new NetworkConditions(spec.delayMs(), spec.jitterMs(), spec.loss(), spec.duplicate()));
        int robots = robotClocks.length;
        endpoints = new Transport[robots];
        crashed = new boolean[robots];
        for (int id = 0; id < robots; id++) {
            endpoints[id] = radio.endpoint(id, robotClocks[id]);
        }
    }

    /** From now on robots' sends wait for {@link #releaseHeldSends()}: see {@link SimulatedRadio#holdSends()}. */
    void holdSends() {
        radio.holdSends();
    }

    /**
     * Sends the robots' held sends, in the order of time, sender and the sender's own order; the
     * queueing of their deliveries on the robots' clocks shared out by {@code spread}, or here if
     * it is null ({@link SimulatedRadio#releaseHeldSends(SimulatedRadio.Spread)}).
     */
    void releaseHeldSends(SimulatedRadio.Spread spread) {
        radio.releaseHeldSends(spread);
    }

    /** The shortest delay of any datagram: how long robots may run apart. */
    long shortestDelayMicros() {
        return radio.shortestDelayMicros();
    }

    /** Robots in reach of each other within the radio range in the plane, as the world's spatial grid finds them. */
    private record RadioRange(World world, double rangeMm) implements RadioReach {
        @Override
        public boolean reaches(int from, int to) {
            return world.withinRange(from, to, rangeMm);
        }

        @Override
        public void forEachReached(int from, IntConsumer visitor) {
            // Live robots only: a crashed one could not hear.
            world.forEachInRange(from, rangeMm, visitor);
        }
    }

    Transport endpoint(int id) {
        return endpoints[id];
    }

    /** Messages between robots of different {@code groups} are dropped until {@link #heal()}. */
    void partition(List<List<Integer>> groups) {
        radio.partition(groups);
    }

    void heal() {
        radio.heal();
    }

    /** The robot's radio is off for good. */
    void silence(int id) {
        crashed[id] = true;
        endpoints[id].close();
    }

    /** Turns robot {@code id}'s radio on or off: while off, what it sends and what is sent to it is lost. */
    void radio(int id, boolean on) {
        radio.setRadio(id, on);
    }

    boolean radioOn(int id) {
        return radio.radioOn(id) && !crashed[id];
    }

    long sent() {
        return radio.sent();
    }

    long delivered() {
        return radio.stats().delivered();
    }

    /** Lost, cut by a partition, out of range or unheard: every datagram sent that did not arrive. */
    long lost() {
        return radio.stats().undelivered();
    }

    /** Shared-memory updates not yet delivered (anti-entropy digests, always flowing, are not counted). */
    long updatesInFlight() {
        return radio.inFlight(MessageKind.DSM_UPDATE);
    }
}
