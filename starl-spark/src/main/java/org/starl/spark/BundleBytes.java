package org.starl.spark;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.io.UncheckedIOException;
import org.starl.sweep.SweepBundle;

/**
 * A {@link SweepBundle} as the bytes of its Java serialization, which is how it is broadcast.
 * A broadcast value goes through the cluster's {@code spark.serializer}, and Kryo, a common
 * choice there, cannot make records; an array of bytes every serializer carries.
 */
final class BundleBytes {
    private BundleBytes() {
    }

    /** The bundle's bytes. */
    static byte[] of(SweepBundle bundle) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
            out.writeObject(bundle);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot serialize the sweep's bundle: " + e.getMessage(), e);
        }
        return bytes.toByteArray();
    }

    /** The bundle that {@link #of} made these bytes of. */
    static SweepBundle read(byte[] bytes) {
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes))) {
            return (SweepBundle) in.readObject();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the sweep's bundle: " + e.getMessage(), e);
        } catch (ClassNotFoundException e) {
            throw new IllegalStateException("this executor lacks StarL's class " + e.getMessage(), e);
        }
    }
}
