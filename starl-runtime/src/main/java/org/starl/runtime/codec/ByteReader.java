package org.starl.runtime.codec;

import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;

/**
 * Reads the fields {@link ByteWriter} writes, from untrusted bytes: every read checks what
 * remains and throws {@link MalformedPayloadException}, never anything else.
 */
public final class ByteReader {
    private final byte[] bytes;
    private int position;

    /** A reader over all of {@code bytes}. */
    public ByteReader(byte[] bytes) {
        this.bytes = bytes;
    }

    /** Bytes not yet read. */
    public int remaining() {
        return bytes.length - position;
    }

    /** True if every byte was read. */
    public boolean atEnd() {
        return position == bytes.length;
    }

    /** Throws unless every byte was read: trailing garbage is malformed. */
    public void expectEnd() {
        if (!atEnd()) {
            throw new MalformedPayloadException(remaining() + " unexpected trailing bytes");
        }
    }

    /** One unsigned byte. */
    public int readByte() {
        need(1, "a byte");
        return bytes[position++] & 0xFF;
    }

    /** An unsigned LEB128 varint of at most 10 bytes. */
    public long readVarLong() {
        long result = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            int b = readByte();
            result |= (long) (b & 0x7F) << shift;
            if ((b & 0x80) == 0) {
                return result;
            }
        }
        throw new MalformedPayloadException("varint longer than 10 bytes");
    }

    /** A varint that must lie in [0, max]; {@code max} is evaluated before the varint is read. */
    public int readCount(int max, String what) {
        long value = readVarLong();
        if (value < 0 || value > max) {
            throw new MalformedPayloadException(what + " " + value + " is out of range 0.." + max);
        }
        return (int) value;
    }

    /** A zigzag varint. */
    public long readZigZag() {
        long raw = readVarLong();
        return (raw >>> 1) ^ -(raw & 1);
    }

    /** 8 big-endian IEEE-754 bytes. */
    public double readDouble() {
        return Double.longBitsToDouble(readLong());
    }

    /** 8 bytes, big-endian. */
    public long readLong() {
        need(8, "8 bytes");
        long bits = 0;
        for (int i = 0; i < 8; i++) {
            bits = (bits << 8) | (bytes[position++] & 0xFF);
        }
        return bits;
    }

    /** A varint length and that many bytes of valid UTF-8. */
    public String readString() {
        long declared = readVarLong();
        if (declared < 0 || declared > remaining()) {
            throw new MalformedPayloadException("string length " + declared + " exceeds the " + remaining()
                    + " bytes that remain");
        }
        int length = (int) declared;
        if (isAscii(position, length)) {
            // The common case (variable names): no decoder needed.
            String text = new String(bytes, position, length, StandardCharsets.ISO_8859_1);
            position += length;
            return text;
        }
        try {
            String text = StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(bytes, position, length))
                    .toString();
            position += length;
            return text;
        } catch (CharacterCodingException e) {
            throw new MalformedPayloadException("string is not valid UTF-8");
        }
    }

    private boolean isAscii(int from, int length) {
        for (int i = from; i < from + length; i++) {
            if (bytes[i] < 0) {
                return false;
            }
        }
        return true;
    }

    private void need(int count, String what) {
        if (remaining() < count) {
            throw new MalformedPayloadException("truncated: expected " + what + " at byte " + position);
        }
    }
}
