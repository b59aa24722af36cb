package org.starl.runtime.dsm;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.net.MessageKind;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

class WriteSetTest {

    @Test
    void aWriteSetKeepsItsPayloadsAsGivenAndCannotBeChanged() {
        List<byte[]> payloads = new ArrayList<>();
        payloads.add(new byte[] {1, 2});
        WriteSet writes = WriteSet.of(payloads);
        payloads.add(new byte[] {3});
        assertThat(writes.payloads()).hasSize(1);
        assertThat(writes.payloads().get(0)).containsExactly(1, 2);
        assertThatThrownBy(() -> writes.payloads().add(new byte[0])).isInstanceOf(UnsupportedOperationException.class);
        assertThat(WriteSet.of(new ArrayList<>())).isSameAs(WriteSet.NONE);
        assertThat(WriteSet.NONE.isEmpty()).isTrue();
    }

    @Test
    void theWritesAnEffectPublishesAreTheUpdateItBroadcastAndMergeElsewhere() {
        ManualClock clock = new ManualClock();
        DirectChannels network = new DirectChannels(clock, 2);
        RandomSource seeds = RandomSource.seeded(1);
        SharedMemory writer = new SharedMemory(network.channel(0), 2, clock, seeds.split(), TraceSink.NONE,
                DsmConfig.DEFAULT);
        MwVariable<Long> count = writer.multiWriter("count", ValueType.INT, 0L);
        // The reader gets the writes by the lock's route only: not subscribed to the network's copy.
        SharedMemory reader = new SharedMemory(new DirectChannels(clock, 2).channel(1), 2, clock, seeds.split(),
                TraceSink.NONE, DsmConfig.DEFAULT);
        MwVariable<Long> readCount = reader.multiWriter("count", ValueType.INT, 0L);

        assertThat(writer.publishPending()).as("nothing written").isSameAs(WriteSet.NONE);
        count.set(7L);
        WriteSet writes = writer.publishPending();
        assertThat(network.log()).hasSize(1);
        assertThat(network.log().get(0).kind()).isEqualTo(MessageKind.DSM_UPDATE);
        assertThat(writes.payloads()).hasSize(1);
        assertThat(writes.payloads().get(0)).isEqualTo(network.log().get(0).payload());
        assertThat(reader.mergeUpdates(writes)).containsExactly("count");
        assertThat(readCount.get()).isEqualTo(7L);
    }
}
