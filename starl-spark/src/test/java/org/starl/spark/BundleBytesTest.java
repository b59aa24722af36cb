package org.starl.spark;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.apache.spark.SparkConf;
import org.apache.spark.serializer.JavaSerializer;
import org.apache.spark.serializer.KryoSerializer;
import org.apache.spark.serializer.SerializerInstance;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sweep.SweepBundle;
import org.starl.sweep.SweepLoader;
import scala.reflect.ClassTag;
import scala.reflect.ClassTag$;

class BundleBytesTest {
    private static final ClassTag<byte[]> BYTES = ClassTag$.MODULE$.apply(byte[].class);

    @Test
    void theBroadcastBytesComeBackAsTheSameBundleThroughKryoAndJavaSerialization(@TempDir Path dir) throws Exception {
        SweepBundle bundle = SweepBundle.of(new SweepLoader().load(WallTourSweep.in(dir)));
        byte[] bytes = BundleBytes.of(bundle);

        for (SerializerInstance serializer : new SerializerInstance[] {
                new KryoSerializer(new SparkConf()).newInstance(), new JavaSerializer(new SparkConf()).newInstance()}) {
            byte[] carried = serializer.deserialize(serializer.serialize(bytes, BYTES), BYTES);
            SweepBundle back = BundleBytes.read(carried);

            assertThat(back.digest()).isEqualTo(bundle.digest());
            assertThat(back.sweepFile()).isEqualTo("examples/tour.sweep.json");
            assertThat(back.files().keySet()).containsExactly("apps/reach-avoid-tour/tour.starl",
                    "examples/tour.sweep.json", "examples/wall-tour.json");
        }
    }
}
