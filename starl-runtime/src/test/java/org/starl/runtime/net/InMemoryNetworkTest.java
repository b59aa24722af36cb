package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;

class InMemoryNetworkTest {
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
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(1));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(1_000, 0, 0.3, 0));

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
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(2));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(500, 100, 0, 0.3));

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
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(3));
        Transport sender = network.endpoint(1);
        List<Long> delays = new ArrayList<>();
        List<Integer> order = new ArrayList<>();
        network.endpoint(2).setReceiver(d -> {
            delays.add(clock.nowMicros() - sentAt(d));
            order.add(index(d));
        });
        network.setConditions(new NetworkConditions(5_000, 2_000, 0, 0));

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
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(4));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(2_000, 0, 0, 0));

        sender.send(2, numbered(7, 0));
        assertThat(arrivals).isEmpty();
        clock.advanceTo(1_999);
        assertThat(arrivals).isEmpty();
        clock.advanceTo(2_000);
        assertThat(arrivals).containsExactly(new Arrival(2_000, 2, 7));
    }

    @Test
    void evenWithoutDelayADatagramArrivesOnlyWhenTheClockRuns() {
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(4));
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
        InMemoryNetwork network = new InMemoryNetwork(scenarioClock, RandomSource.seeded(seed));
        network.setConditions(new NetworkConditions(3_000, 2_500, 0.2, 0.1));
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
                network.setPartitioned(0, 1, true);
            }
            robots.get(round % 4).broadcast(numbered(round, scenarioClock.nowMicros()));
        }
        scenarioClock.advanceBy(10_000);
        return arrivals;
    }

    @Test
    void aPartitionCutsALinkBothWaysUntilRestored() {
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(5));
        Transport one = network.endpoint(1);
        Transport two = network.endpoint(2);
        List<Arrival> atOne = recordArrivals(one);
        List<Arrival> atTwo = recordArrivals(two);
        List<Arrival> atThree = recordArrivals(network.endpoint(3));

        network.setPartitioned(2, 1, true);
        one.broadcast(numbered(1, 0));
        two.send(1, numbered(2, 0));
        clock.advanceBy(1);
        assertThat(network.isPartitioned(1, 2)).isTrue();
        assertThat(atTwo).isEmpty();
        assertThat(atOne).isEmpty();
        assertThat(atThree).extracting(Arrival::index).containsExactly(1);
        assertThat(network.stats().cut()).isEqualTo(2);

        network.setPartitioned(1, 2, false);
        two.send(1, numbered(3, 0));
        clock.advanceBy(1);
        assertThat(atOne).extracting(Arrival::index).containsExactly(3);
    }

    @Test
    void newConditionsApplyToLaterSendsAndDatagramsInFlightKeepTheirFate() {
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(6));
        Transport sender = network.endpoint(1);
        List<Arrival> arrivals = recordArrivals(network.endpoint(2));
        network.setConditions(new NetworkConditions(1_000, 0, 0, 0));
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
    void aBroadcastReachesEveryOtherEndpointAndEachGetsItsOwnCopy() {
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(7));
        Transport sender = network.endpoint(5);
        List<byte[]> received = new ArrayList<>();
        for (int id : new int[] {3, 9, 1}) {
            network.endpoint(id).setReceiver(d -> {
                received.add(d.clone());
                d[0] = 99;
            });
        }
        sender.setReceiver(d -> received.add(new byte[] {-1}));

        sender.broadcast(numbered(4, 0));
        clock.advanceBy(1);

        assertThat(received).hasSize(3).allSatisfy(d -> assertThat(index(d)).isEqualTo(4));
        assertThat(sender.stats()).isEqualTo(new TransportStats(3, 0, 0));
    }

    @Test
    void endpointsCountWhatTheyDrop() {
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(8));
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
        InMemoryNetwork network = new InMemoryNetwork(clock, RandomSource.seeded(9));
        network.setConditions(new NetworkConditions(1_000, 0, 0, 0));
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
        assertThat(new NetworkConditions(10, 10, 1, 1).jitterMicros()).isEqualTo(10);
    }
}
