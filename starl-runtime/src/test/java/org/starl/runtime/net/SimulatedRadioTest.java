package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.tuple;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntConsumer;
import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;

class SimulatedRadioTest {
    private static final int DATAGRAMS = 10_000;
    /** Three standard deviations of a binomial count of 10,000 draws at p = 0.3 (sqrt(10000 * 0.3 * 0.7) = 46). */
    private static final int BINOMIAL_TOLERANCE = 140;

    private final ManualClock clock = new ManualClock();

    private static byte[] numbered(int index, long sentAtMicros) {
        return ByteBuffer.allocate(12).putInt(index).putLong(sentAtMicros).array();
    }

    private static int index(byte[] datagram) {
        return ByteBuffer.wrap(datagram).getInt(0);
    }

    private static long sentAt(byte[] datagram) {
        return ByteBuffer.wrap(datagram).getLong(4);
    }

    /** One received datagram: when, where, which. */
    private record Arrival(long atMicros, int receiverId, int index) {
    }

    private List<Arrival> recordArrivals(Transport endpoint) {
        List<Arrival> arrivals = new ArrayList<>();
        endpoint.setReceiver(d -> arrivals.add(new Arrival(clock.nowMicros(), endpoint.selfId(), index(d))));
        return arrivals;
    }

    @Test
    void aLossProbabilityOfThirtyPercentLosesAboutThirtyPercent() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(1));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(1, 0, 0.3, 0));

        for (int i = 0; i < DATAGRAMS; i++) {
            sender.send(2, numbered(i, 0));
        }
        clock.advanceBy(1_000);

        assertThat(network.stats().lost()).isBetween(3_000L - BINOMIAL_TOLERANCE, 3_000L + BINOMIAL_TOLERANCE);
        assertThat(arrivals).hasSize((int) (DATAGRAMS - network.stats().lost()));
        assertThat(network.stats().delivered()).isEqualTo(arrivals.size());
        assertThat(sender.stats().sent()).isEqualTo(DATAGRAMS);
    }

    @Test
    void duplicatesArriveTwice() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(2));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(0.5, 0.1, 0, 0.3));

        for (int i = 0; i < DATAGRAMS; i++) {
            sender.send(2, numbered(i, 0));
        }
        clock.advanceBy(1_000);

        Map<Integer, Integer> copies = new HashMap<>();
        arrivals.forEach(a -> copies.merge(a.index(), 1, Integer::sum));
        long twice = copies.values().stream().filter(c -> c == 2).count();
        assertThat(copies).hasSize(DATAGRAMS);
        assertThat(copies.values()).allMatch(c -> c == 1 || c == 2);
        assertThat(twice).isEqualTo(network.stats().duplicated())
                .isBetween(3_000L - BINOMIAL_TOLERANCE, 3_000L + BINOMIAL_TOLERANCE);
        assertThat(arrivals).hasSize(DATAGRAMS + (int) twice);
    }

    @Test
    void delaysStayWithinDelayPlusOrMinusJitterAndReorder() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(3));
        Transport sender = network.endpoint(1);
        List<Long> delays = new ArrayList<>();
        List<Integer> order = new ArrayList<>();
        network.endpoint(2).setReceiver(d -> {
            delays.add(clock.nowMicros() - sentAt(d));
            order.add(index(d));
        });
        network.setConditions(new NetworkConditions(5, 2, 0, 0));

        for (int i = 0; i < 2_000; i++) {
            clock.advanceTo(i * 100L);
            sender.send(2, numbered(i, clock.nowMicros()));
        }
        clock.advanceBy(10_000);

        assertThat(delays).hasSize(2_000).allMatch(d -> d >= 3_000 && d <= 7_000);
        assertThat(delays.stream().mapToLong(Long::longValue).min().getAsLong()).isLessThan(3_100);
        assertThat(delays.stream().mapToLong(Long::longValue).max().getAsLong()).isGreaterThan(6_900);
        List<Integer> sorted = new ArrayList<>(order);
        sorted.sort(null);
        assertThat(order).as("jitter larger than the send interval reorders").isNotEqualTo(sorted);
    }

    @Test
    void deliveriesAreClockEventsAfterTheDelay() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(4));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(2, 0, 0, 0));

        sender.send(2, numbered(7, 0));
        assertThat(arrivals).isEmpty();
        clock.advanceTo(1_999);
        assertThat(arrivals).isEmpty();
        clock.advanceTo(2_000);
        assertThat(arrivals).containsExactly(new Arrival(2_000, 2, 7));
    }

    @Test
    void evenWithoutDelayADatagramArrivesOnlyWhenTheClockRuns() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(4));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));

        sender.send(2, numbered(1, 0));
        assertThat(arrivals).isEmpty();
        assertThat(clock.runNext()).isTrue();
        assertThat(arrivals).containsExactly(new Arrival(0, 2, 1));
    }

    @Test
    void theSameSeedGivesTheSameDeliveriesAndAnotherSeedOthers() {
        assertThat(scenario(42)).isEqualTo(scenario(42));
        assertThat(scenario(42)).isNotEqualTo(scenario(43));
    }

    /** Four robots broadcasting through lossy, jittery, duplicating links, with a partition half-way. */
    private List<Arrival> scenario(long seed) {
        ManualClock scenarioClock = new ManualClock();
        SimulatedRadio network = new SimulatedRadio(scenarioClock, RandomSource.seeded(seed));
        network.setConditions(new NetworkConditions(3, 2.5, 0.2, 0.1));
        List<Arrival> arrivals = new ArrayList<>();
        List<Transport> robots = new ArrayList<>();
        for (int id = 0; id < 4; id++) {
            Transport robot = network.endpoint(id);
            robot.setReceiver(d -> arrivals.add(new Arrival(scenarioClock.nowMicros(), robot.selfId(), index(d))));
            robots.add(robot);
        }
        for (int round = 0; round < 200; round++) {
            scenarioClock.advanceTo(round * 1_000L);
            if (round == 100) {
                network.partition(List.of(List.of(0, 2, 3), List.of(1)));
            }
            robots.get(round % 4).broadcast(numbered(round, scenarioClock.nowMicros()));
        }
        scenarioClock.advanceBy(10_000);
        return arrivals;
    }

    @Test
    void aPartitionCutsRobotsOfDifferentGroupsBothWaysUntilHealed() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(5));
        Transport one = network.endpoint(1);
        Transport two = network.endpoint(2);
        List<Arrival> atOne = recordArrivals(one);
        List<Arrival> atTwo = recordArrivals(two);
        List<Arrival> atThree = recordArrivals(network.endpoint(3));

        network.partition(List.of(List.of(1, 3), List.of(2)));
        one.broadcast(numbered(1, 0));
        two.send(1, numbered(2, 0));
        clock.advanceBy(1);
        assertThat(network.isCut(1, 2)).isTrue();
        assertThat(network.isCut(3, 1)).isFalse();
        assertThat(atTwo).isEmpty();
        assertThat(atOne).isEmpty();
        assertThat(atThree).extracting(Arrival::index).containsExactly(1);
        assertThat(network.stats().cut()).isEqualTo(2);

        network.heal();
        two.send(1, numbered(3, 0));
        clock.advanceBy(1);
        assertThat(atOne).extracting(Arrival::index).containsExactly(3);
    }

    @Test
    void newConditionsApplyToLaterSendsAndDatagramsInFlightKeepTheirFate() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(6));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(1, 0, 0, 0));
        sender.send(2, numbered(1, 0));

        network.setConditions(new NetworkConditions(0, 0, 1.0, 0));
        sender.send(2, numbered(2, 0));
        clock.advanceBy(1_000);
        assertThat(arrivals).extracting(Arrival::index).containsExactly(1);

        network.setConditions(NetworkConditions.IDEAL);
        sender.send(2, numbered(3, 0));
        clock.advanceBy(1);
        assertThat(arrivals).extracting(Arrival::index).containsExactly(1, 3);
        assertThat(network.conditions()).isEqualTo(NetworkConditions.IDEAL);
    }

    @Test
    void aBroadcastReachesEveryOtherEndpointAsOneCopyTheSenderCanNoLongerChange() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(7));
        Transport sender = network.endpoint(5);
        List<byte[]> received = new ArrayList<>();
        for (int id : new int[] {3, 9, 1}) {
            network.endpoint(id).setReceiver(received::add);
        }
        sender.setReceiver(d -> received.add(new byte[] {-1}));

        byte[] datagram = numbered(4, 0);
        sender.broadcast(datagram);
        datagram[0] = 99;
        clock.advanceBy(1);

        assertThat(received).hasSize(3).allSatisfy(d -> assertThat(index(d)).isEqualTo(4));
        assertThat(received.get(1)).as("one copy for all, so that a broadcast's tag is verified once (TagMemo)")
                .isSameAs(received.get(0)).isSameAs(received.get(2)).isNotSameAs(datagram);
        assertThat(sender.stats()).isEqualTo(new TransportStats(3, 0, 0));
    }

    @Test
    void endpointsCountWhatTheyDrop() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(8));
        Transport one = network.endpoint(1);
        Transport two = network.endpoint(2);
        Transport deaf = network.endpoint(3);
        List<Arrival> atTwo = recordArrivals(two);

        one.send(42, numbered(1, 0));
        one.send(2, new byte[FrameCodec.MAX_DATAGRAM_BYTES + 1]);
        one.send(3, numbered(2, 0));
        one.send(2, numbered(3, 0));
        clock.advanceBy(1);
        two.close();
        one.send(2, numbered(4, 0));
        two.send(1, numbered(5, 0));
        clock.advanceBy(1);

        assertThat(atTwo).extracting(Arrival::index).containsExactly(3);
        assertThat(one.stats()).isEqualTo(new TransportStats(3, 0, 2));
        assertThat(deaf.stats()).isEqualTo(new TransportStats(0, 0, 1));
        assertThat(two.stats()).isEqualTo(new TransportStats(0, 1, 2));
    }

    @Test
    void anIdHasOneOpenEndpointAndMayRejoinAfterClosingIt() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(9));
        network.setConditions(new NetworkConditions(1, 0, 0, 0));
        Transport sender = network.endpoint(1);
        Transport first = network.endpoint(2);
        assertThatThrownBy(() -> network.endpoint(2)).isInstanceOf(IllegalArgumentException.class);

        sender.send(2, numbered(1, 0));
        first.close();
        Transport restarted = network.endpoint(2);
        List<Arrival> arrivals = recordArrivals(restarted);
        clock.advanceBy(1_000);

        assertThat(arrivals).as("in flight to the old process, received by the new one")
                .extracting(Arrival::index).containsExactly(1);
        assertThat(first.stats()).isEqualTo(new TransportStats(0, 0, 0));
    }

    @Test
    void conditionsOutsideTheirRangesAreRefused() {
        assertThatThrownBy(() -> new NetworkConditions(-1, 0, 0, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new NetworkConditions(10, 11, 0, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new NetworkConditions(10, 5, 1.5, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new NetworkConditions(10, 5, 0, Double.NaN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new NetworkConditions(Double.POSITIVE_INFINITY, 0, 0, 0))
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new NetworkConditions(Double.NaN, 0, 0, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThat(new NetworkConditions(10, 10, 1, 1).jitterMs()).isEqualTo(10.0);
    }

    @Test
    void deliveryTimesAreRoundedToTheTickAndOneEventDeliversEverythingDueThen() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(10));
        Transport sender = network.endpoint(0);
        List<Arrival> arrivals = new ArrayList<>();
        for (int id = 1; id <= 5; id++) {
            Transport robot = network.endpoint(id);
            robot.setReceiver(d -> arrivals.add(new Arrival(clock.nowMicros(), robot.selfId(), index(d))));
        }
        clock.advanceTo(30);
        network.setConditions(new NetworkConditions(1.04, 0, 0, 0));
        sender.broadcast(numbered(1, 0));
        assertThat(clock.pendingTasks()).as("five deliveries due at one tick, one event").isEqualTo(1);
        network.setConditions(new NetworkConditions(1.06, 0, 0, 0));
        sender.send(3, numbered(2, 0));
        clock.advanceBy(2_000);

        assertThat(arrivals).containsExactly(new Arrival(1_030, 1, 1), new Arrival(1_030, 2, 1),
                new Arrival(1_030, 3, 1), new Arrival(1_030, 4, 1), new Arrival(1_030, 5, 1),
                new Arrival(1_130, 3, 2));
    }

    @Test
    void eachRecipientsFateIsDrawnInTheDocumentedOrder() {
        NetworkConditions conditions = new NetworkConditions(10, 5, 0.4, 0.5);
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(12));
        network.setConditions(conditions);
        Transport sender = network.endpoint(0);
        List<Arrival> arrivals = new ArrayList<>();
        for (int id = 1; id <= 20; id++) {
            Transport robot = network.endpoint(id);
            robot.setReceiver(d -> arrivals.add(new Arrival(clock.nowMicros(), robot.selfId(), index(d))));
        }
        sender.broadcast(numbered(1, 0));
        clock.advanceBy(20_000);

        // The same stream, drawn as the class comment says: loss; then delay, duplication, the duplicate's delay.
        RandomSource draws = RandomSource.seeded(12);
        List<Arrival> expected = new ArrayList<>();
        for (int id = 1; id <= 20; id++) {
            if (draws.chance(conditions.lossProbability())) {
                continue;
            }
            expected.add(new Arrival(dueMicros(draws, conditions), id, 1));
            if (draws.chance(conditions.duplicateProbability())) {
                expected.add(new Arrival(dueMicros(draws, conditions), id, 1));
            }
        }
        // Deliveries due at the same tick arrive in the order they were sent.
        expected.sort((a, b) -> Long.compare(a.atMicros(), b.atMicros()));
        assertThat(arrivals).isEqualTo(expected);
        assertThat(network.stats().lost() + network.stats().delivered() - network.stats().duplicated())
                .isEqualTo(network.stats().sent()).isEqualTo(20);
    }

    private static long dueMicros(RandomSource draws, NetworkConditions conditions) {
        double delayMs = conditions.delayMs() + draws.nextDouble(-conditions.jitterMs(), conditions.jitterMs());
        return Math.round(delayMs * 1000 / SimulatedRadio.DELIVERY_TICK_MICROS) * SimulatedRadio.DELIVERY_TICK_MICROS;
    }

    /** Robots on a line, reaching those at most two ids away; a broadcast visits them farthest first. */
    private static final class Line implements RadioReach {
        @Override
        public boolean reaches(int from, int to) {
            return Math.abs(from - to) <= 2;
        }

        @Override
        public void forEachReached(int from, IntConsumer visitor) {
            for (int offset : new int[] {2, -2, 1, -1}) {
                visitor.accept(from + offset);
            }
        }
    }

    @Test
    void aReachRuleDecidesWhoHearsAndInWhichOrderABroadcastIsDrawn() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(13), new Line());
        List<Arrival> arrivals = new ArrayList<>();
        List<Transport> robots = new ArrayList<>();
        for (int id = 0; id < 6; id++) {
            Transport robot = network.endpoint(id);
            robot.setReceiver(d -> arrivals.add(new Arrival(clock.nowMicros(), robot.selfId(), index(d))));
            robots.add(robot);
        }

        robots.get(2).broadcast(numbered(1, 0));
        robots.get(0).send(5, numbered(2, 0));
        robots.get(0).send(1, numbered(3, 0));
        clock.advanceBy(1);

        assertThat(arrivals).extracting(Arrival::receiverId, Arrival::index).containsExactly(
                tuple(4, 1), tuple(0, 1),
                tuple(3, 1), tuple(1, 1),
                tuple(1, 3));
        assertThat(network.stats()).isEqualTo(new NetworkStats(6, 5, 0, 0, 1, 0));
        assertThat(robots.get(0).stats().sent()).as("out of reach, it still left the sender").isEqualTo(2);
    }

    /** What a run of {@link #unicastsOnALine} shows: every arrival, and the radio's and each sender's counts. */
    private record LineRun(List<Arrival> arrivals, NetworkStats stats, List<Long> sentBy) {
    }

    /**
     * Six participants on clocks of their own, on the {@link Line}, each unicast to every other
     * (most out of reach) and broadcast, under loss and jitter; with {@code hold}, while sends are
     * held, the robots' windows run in an order of their own and then are released.
     */
    private static LineRun unicastsOnALine(boolean hold) {
        int team = 6;
        SimulatedRadio network = new SimulatedRadio(new ManualClock(), RandomSource.seeded(21), new Line());
        network.setConditions(new NetworkConditions(5, 4, 0.2, 0));
        ManualClock[] clocks = new ManualClock[team];
        Transport[] endpoints = new Transport[team];
        List<Arrival> arrivals = new ArrayList<>();
        for (int id = 0; id < team; id++) {
            ManualClock own = new ManualClock();
            Transport endpoint = network.endpoint(id, own);
            endpoint.setReceiver(d -> arrivals.add(new Arrival(own.nowMicros(), endpoint.selfId(), index(d))));
            clocks[id] = own;
            endpoints[id] = endpoint;
        }
        if (hold) {
            network.holdSends();
        }
        int[] order = hold ? new int[] {4, 1, 5, 0, 3, 2} : new int[] {0, 1, 2, 3, 4, 5};
        for (int id : order) {
            clocks[id].advanceTo(10);
            for (int to = 0; to < team; to++) {
                if (to != id) {
                    endpoints[id].send(to, numbered(10 * id + to, 0));
                }
            }
            endpoints[id].broadcast(numbered(100 + id, 0));
        }
        if (hold) {
            assertThat(network.stats().sent()).as("nothing counted before the release").isZero();
            assertThat(endpoints[0].stats().sent()).isZero();
            network.releaseHeldSends();
        }
        for (ManualClock own : clocks) {
            own.advanceTo(100_000);
        }
        arrivals.sort(java.util.Comparator.comparingInt(Arrival::receiverId).thenComparingLong(Arrival::atMicros)
                .thenComparingInt(Arrival::index));
        List<Long> sentBy = java.util.Arrays.stream(endpoints).map(e -> e.stats().sent()).toList();
        return new LineRun(arrivals, network.stats(), sentBy);
    }

    @Test
    void heldUnicastsOutOfReachAreCountedAtTheReleaseAndTheRestDeliveredAsIfSentInOrder() {
        LineRun held = unicastsOnALine(true);
        LineRun inOrder = unicastsOnALine(false);
        // Each of 6 sends 5 unicasts, of which 2 to 4 in reach, and a broadcast to 2 to 4.
        assertThat(held.stats().sent()).isEqualTo(6 * 5 + 18);
        assertThat(held.stats().dropped()).as("out of reach: 30 unicasts less the 18 in reach").isEqualTo(12);
        assertThat(held.arrivals()).hasSizeGreaterThan(20).isEqualTo(inOrder.arrivals());
        assertThat(held.stats()).isEqualTo(inOrder.stats());
        assertThat(held.sentBy()).isEqualTo(inOrder.sentBy()).containsExactly(7L, 8L, 9L, 9L, 8L, 7L);
    }

    @Test
    void aRadioSwitchedOffNeitherSendsNorHearsUntilSwitchedOnAgain() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(14));
        network.setConditions(new NetworkConditions(1, 0, 0, 0));
        Transport one = network.endpoint(1);
        Transport two = network.endpoint(2);
        List<Arrival> atOne = recordArrivals(one);
        List<Arrival> atTwo = recordArrivals(two);

        one.send(2, numbered(1, 0));
        network.setRadio(2, false);
        clock.advanceBy(1_000);
        one.send(2, numbered(2, 0));
        two.send(1, numbered(3, 0));
        clock.advanceBy(1_000);
        assertThat(network.radioOn(2)).isFalse();
        assertThat(atTwo).as("what reached it while off, too, is dropped").isEmpty();
        assertThat(atOne).isEmpty();
        assertThat(network.stats().dropped()).isEqualTo(3);

        network.setRadio(2, true);
        one.send(2, numbered(4, 0));
        two.send(1, numbered(5, 0));
        clock.advanceBy(1_000);
        assertThat(atTwo).extracting(Arrival::index).containsExactly(4);
        assertThat(atOne).extracting(Arrival::index).containsExactly(5);
        assertThatThrownBy(() -> network.setRadio(7, false)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void framesInFlightAreCountedByTheirKind() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(15));
        network.setConditions(new NetworkConditions(5, 0, 0, 0));
        Transport sender = network.endpoint(0);
        network.endpoint(1).setReceiver(d -> { });
        network.endpoint(2).setReceiver(d -> { });
        byte[] update = new byte[20];
        update[3] = (byte) MessageKind.DSM_UPDATE.code();
        byte[] digest = new byte[20];
        digest[3] = (byte) MessageKind.DSM_DIGEST.code();

        sender.broadcast(update);
        sender.send(1, digest);
        assertThat(network.inFlight(MessageKind.DSM_UPDATE)).isEqualTo(2);
        assertThat(network.inFlight(MessageKind.DSM_DIGEST)).isEqualTo(1);
        assertThat(network.inFlight()).isEqualTo(3);
        clock.advanceBy(5_000);
        assertThat(network.inFlight(MessageKind.DSM_UPDATE)).isZero();
        assertThat(network.inFlight()).isZero();
        assertThat(network.stats().delivered()).isEqualTo(3);
    }

    @Test
    void participantIdsOutsideTheFramesRangeAreRefused() {
        SimulatedRadio network = new SimulatedRadio(clock, RandomSource.seeded(16));
        assertThatThrownBy(() -> network.endpoint(-1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> network.endpoint(FrameCodec.MAX_PARTICIPANT_ID + 1))
                .isInstanceOf(IllegalArgumentException.class);
        assertThat(network.endpoint(FrameCodec.MAX_PARTICIPANT_ID).selfId()).isEqualTo(FrameCodec.MAX_PARTICIPANT_ID);
    }

    /** Three participants on clocks of their own: what each receives, stamped with its own clock. */
    private static List<Arrival> heldRun(boolean hold) {
        ManualClock world = new ManualClock();
        SimulatedRadio network = new SimulatedRadio(world, RandomSource.seeded(42));
        network.setConditions(new NetworkConditions(2, 1.5, 0.3, 0.2));
        ManualClock[] clocks = {new ManualClock(), new ManualClock(), new ManualClock()};
        Transport[] endpoints = new Transport[3];
        List<Arrival> arrivals = new ArrayList<>();
        for (int id = 0; id < 3; id++) {
            ManualClock own = clocks[id];
            Transport endpoint = network.endpoint(id, own);
            endpoint.setReceiver(d -> arrivals.add(new Arrival(own.nowMicros(), endpoint.selfId(), index(d))));
            endpoints[id] = endpoint;
        }
        if (hold) {
            network.holdSends();
            // Robot 2 runs its whole window first, then 0, then 1: the order of threads, not of time.
            for (int id : new int[] {2, 0, 1}) {
                for (int k = 0; k < 3; k++) {
                    clocks[id].advanceTo(100L * k + id);
                    endpoints[id].broadcast(numbered(10 * id + k, 0));
                    endpoints[id].send((id + 1) % 3, numbered(100 + 10 * id + k, 0));
                }
            }
            network.releaseHeldSends();
        } else {
            // The same sends one after another in the order of time, then sender.
            for (int k = 0; k < 3; k++) {
                for (int id = 0; id < 3; id++) {
                    clocks[id].advanceTo(100L * k + id);
                    endpoints[id].broadcast(numbered(10 * id + k, 0));
                    endpoints[id].send((id + 1) % 3, numbered(100 + 10 * id + k, 0));
                }
            }
        }
        for (ManualClock own : clocks) {
            own.advanceTo(10_000);
        }
        arrivals.sort(java.util.Comparator.comparingInt(Arrival::receiverId).thenComparingLong(Arrival::atMicros)
                .thenComparingInt(Arrival::index));
        return arrivals;
    }

    /**
     * 48 participants on clocks of their own each broadcast twice while sends are held, and the
     * release queues the deliveries through {@code spread} (null: as drawn): what each receives,
     * in the order its clock delivers it.
     */
    private static List<List<Arrival>> crowdedRelease(SimulatedRadio.Spread spread) {
        int team = 48;
        SimulatedRadio network = new SimulatedRadio(new ManualClock(), RandomSource.seeded(7));
        network.setConditions(new NetworkConditions(5, 4, 0.1, 0.1));
        ManualClock[] clocks = new ManualClock[team];
        Transport[] endpoints = new Transport[team];
        List<List<Arrival>> received = new ArrayList<>();
        for (int id = 0; id < team; id++) {
            ManualClock own = new ManualClock();
            List<Arrival> mine = new ArrayList<>();
            Transport endpoint = network.endpoint(id, own);
            endpoint.setReceiver(d -> mine.add(new Arrival(own.nowMicros(), endpoint.selfId(), index(d))));
            clocks[id] = own;
            endpoints[id] = endpoint;
            received.add(mine);
        }
        network.holdSends();
        for (int id = team - 1; id >= 0; id--) {
            for (int k = 0; k < 2; k++) {
                clocks[id].advanceTo(37L * k + id % 5);
                endpoints[id].broadcast(numbered(100 * id + k, 0));
            }
        }
        network.releaseHeldSends(spread);
        for (ManualClock own : clocks) {
            own.advanceTo(100_000);
        }
        return received;
    }

    @Test
    void aReleaseThatSharesOutItsQueueingDeliversExactlyAsOneThatDoesNot() {
        List<List<Arrival>> here = crowdedRelease(null);
        java.util.concurrent.atomic.AtomicInteger clocksShared = new java.util.concurrent.atomic.AtomicInteger();
        // Each clock's deliveries queued on a thread of its own, the clocks in no particular order.
        List<List<Arrival>> shared = crowdedRelease((count, task) -> {
            clocksShared.addAndGet(count);
            java.util.stream.IntStream.range(0, count).parallel().map(k -> count - 1 - k).forEach(task);
        });
        // 48 x 2 broadcasts to 47 each: more deliveries than a release queues by itself.
        assertThat(clocksShared).hasValue(48);
        assertThat(here.stream().mapToInt(List::size).sum()).isGreaterThan(2_000);
        assertThat(shared).isEqualTo(here);
    }

    @Test
    void heldSendsReleasedGiveTheDeliveriesOfTheSameSendsMadeInTimeAndSenderOrder() {
        List<Arrival> held = heldRun(true);
        assertThat(held).hasSizeGreaterThan(5).isEqualTo(heldRun(false));
    }

    @Test
    void aHeldSendWaitsForTheReleaseAndEachDeliveryIsAnEventOfTheReceiversClock() {
        ManualClock world = new ManualClock();
        ManualClock senderClock = new ManualClock();
        ManualClock receiverClock = new ManualClock();
        SimulatedRadio network = new SimulatedRadio(world, RandomSource.seeded(3));
        network.setConditions(new NetworkConditions(1, 0, 0, 0));
        Transport sender = network.endpoint(0, senderClock);
        Transport receiver = network.endpoint(1, receiverClock);
        List<Long> arrivals = new ArrayList<>();
        receiver.setReceiver(d -> arrivals.add(receiverClock.nowMicros()));
        network.holdSends();
        senderClock.advanceTo(500);
        sender.broadcast(numbered(1, 500));
        assertThat(network.inFlight()).as("held, not yet sent").isZero();
        assertThat(receiverClock.pendingTasks()).isZero();
        network.releaseHeldSends();
        assertThat(network.inFlight()).isEqualTo(1);
        assertThat(world.pendingTasks()).as("nothing on the radio's own clock").isZero();
        assertThat(receiverClock.nextDueMicros()).as("due a millisecond after it was sent").isEqualTo(1_500);
        receiverClock.advanceTo(2_000);
        assertThat(arrivals).containsExactly(1_500L);
        assertThat(network.inFlight()).isZero();
        assertThat(network.stats().delivered()).isEqualTo(1);
        assertThat(network.shortestDelayMicros()).isEqualTo(1_000);
    }
}
