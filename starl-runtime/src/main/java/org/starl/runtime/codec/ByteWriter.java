package org.starl.runtime.codec;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/** Appends compact binary fields to a growing buffer: varints, zigzag varints, doubles, strings. */
public final class ByteWriter {
    private byte[] buffer;
    private int size;

    /** A writer with room for {@code initialCapacity} bytes before it grows. */
    public ByteWriter(int initialCapacity) {
        buffer = new byte[Math.max(16, initialCapacity)];
    }

    /** Bytes written so far. */
    public int size() {
        return size;
    }

    /** One byte (the low 8 bits of {@code value}). */
    public ByteWriter writeByte(int value) {
        ensure(1);
        buffer[size++] = (byte) value;
        return this;
    }

    /** An unsigned LEB128 varint: 7 bits a byte, low bits first. */
    public ByteWriter writeVarLong(long value) {
        ensure(10);
        while ((value & ~0x7FL) != 0) {
            buffer[size++] = (byte) ((value & 0x7F) | 0x80);
            value >>>= 7;
        }
        buffer[size++] = (byte) value;
        return this;
    }

    /** A signed value as a zigzag varint, so small negative numbers stay short. */
    public ByteWriter writeZigZag(long value) {
        return writeVarLong((value << 1) ^ (value >> 63));
    }

    /** A double as its 8 IEEE-754 bytes, big-endian. */
    public ByteWriter writeDouble(double value) {
        return writeLong(Double.doubleToLongBits(value));
    }

    /** 8 bytes, big-endian. */
    public ByteWriter writeLong(long bits) {
        ensure(8);
        for (int shift = 56; shift >= 0; shift -= 8) {
            buffer[size++] = (byte) (bits >>> shift);
        }
        return this;
    }

    /** A string as a varint byte length and its UTF-8 bytes. */
    public ByteWriter writeString(String value) {
        byte[] utf8 = value.getBytes(StandardCharsets.UTF_8);
        writeVarLong(utf8.length);
        ensure(utf8.length);
        System.arraycopy(utf8, 0, buffer, size, utf8.length);
        size += utf8.length;
        return this;
    }

    /** Raw bytes, as they are. */
    public ByteWriter writeBytes(byte[] bytes) {
        ensure(bytes.length);
        System.arraycopy(bytes, 0, buffer, size, bytes.length);
        size += bytes.length;
        return this;
    }

    /** Forgets everything after the first {@code newSize} bytes (to undo a field that did not fit). */
    public void truncate(int newSize) {
        if (newSize < 0 || newSize > size) {
            throw new IllegalArgumentException("cannot truncate " + size + " bytes to " + newSize);
        }
        size = newSize;
    }

    /** A copy of the bytes written. */
    public byte[] toByteArray() {
        return Arrays.copyOf(buffer, size);
    }

    private void ensure(int extra) {
        if (size + extra > buffer.length) {
            buffer = Arrays.copyOf(buffer, Math.max(buffer.length * 2, size + extra));
        }
    }
}
