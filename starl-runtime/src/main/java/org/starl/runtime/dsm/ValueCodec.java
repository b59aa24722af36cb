package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.codec.ByteReader;
import org.starl.runtime.codec.ByteWriter;
import org.starl.runtime.codec.MalformedPayloadException;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.util.Lists;

/**
 * Shared values on the wire, each introduced by its kind's tag ({@link ValueType.Kind#tag()}):
 * Int as a zigzag varint, Float as 8 bytes, Bool as one byte 0 or 1, String as length and
 * UTF-8, ItemPosition as three Floats, a list as its count and its elements.
 */
final class ValueCodec {
    /** Lists of lists of ... at most this deep; deeper input is malformed. */
    private static final int MAX_DEPTH = 8;

    private ValueCodec() {
    }

    static void write(ByteWriter out, Object value) {
        if (value instanceof Long v) {
            out.writeByte(ValueType.Kind.INT.tag()).writeZigZag(v);
        } else if (value instanceof Double v) {
            out.writeByte(ValueType.Kind.FLOAT.tag()).writeDouble(v);
        } else if (value instanceof Boolean v) {
            out.writeByte(ValueType.Kind.BOOL.tag()).writeByte(v ? 1 : 0);
        } else if (value instanceof String v) {
            out.writeByte(ValueType.Kind.STRING.tag()).writeString(v);
        } else if (value instanceof ItemPosition v) {
            out.writeByte(ValueType.Kind.POSITION.tag()).writeDouble(v.x()).writeDouble(v.y()).writeDouble(v.z());
        } else if (value instanceof List<?> list) {
            out.writeByte(ValueType.Kind.LIST.tag()).writeVarLong(list.size());
            for (Object element : list) {
                write(out, element);
            }
        } else {
            throw new IllegalArgumentException("not a shared value: " + value);
        }
    }

    static Object read(ByteReader in) {
        return read(in, 0);
    }

    private static Object read(ByteReader in, int depth) {
        int tag = in.readByte();
        if (tag == ValueType.Kind.INT.tag()) {
            return in.readZigZag();
        } else if (tag == ValueType.Kind.FLOAT.tag()) {
            return in.readDouble();
        } else if (tag == ValueType.Kind.BOOL.tag()) {
            int b = in.readByte();
            if (b > 1) {
                throw new MalformedPayloadException("Bool byte " + b + " is neither 0 nor 1");
            }
            return b == 1;
        } else if (tag == ValueType.Kind.STRING.tag()) {
            return in.readString();
        } else if (tag == ValueType.Kind.POSITION.tag()) {
            return new ItemPosition(in.readDouble(), in.readDouble(), in.readDouble());
        } else if (tag == ValueType.Kind.LIST.tag()) {
            if (depth >= MAX_DEPTH) {
                throw new MalformedPayloadException("lists nested deeper than " + MAX_DEPTH);
            }
            // Every element takes at least one byte, which bounds the count by what remains.
            int count = in.readCount(in.remaining(), "list size");
            List<Object> elements = new ArrayList<>(count);
            for (int i = 0; i < count; i++) {
                elements.add(read(in, depth + 1));
            }
            return Lists.copyOf(elements);
        }
        throw new MalformedPayloadException("unknown value tag " + tag);
    }
}
