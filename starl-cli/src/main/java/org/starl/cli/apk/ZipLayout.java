package org.starl.cli.apk;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.CRC32;
import java.util.zip.Deflater;

/**
 * A zip archive laid out as an APK must be: entries stored uncompressed start at an offset
 * that is a multiple of 4 (the check of {@code zipalign -c 4}; the phone maps them straight
 * from the file), padded with zeros in the local header's extra field as zipalign does. No
 * data descriptors, no zip64, a fixed time stamp (the same input gives the same bytes).
 */
final class ZipLayout {
    /** Where stored entries' data must start. */
    static final int ALIGNMENT = 4;

    private static final int LOCAL_HEADER = 0x04034b50;
    private static final int CENTRAL_HEADER = 0x02014b50;
    private static final int END_OF_CENTRAL_DIRECTORY = 0x06054b50;
    /** 1981-01-01 00:00, the earliest date every zip tool reads the same way. */
    private static final int DOS_TIME = 0;
    private static final int DOS_DATE = (1 << 5) | 1 | ((1981 - 1980) << 9);
    /** Bit 11: names are UTF-8. */
    private static final int UTF8_NAMES = 1 << 11;

    private record Entry(String name, byte[] data, boolean stored) {
    }

    /** The archive in its three parts, which APK Signature Scheme v2 digests separately. */
    record Parts(byte[] entries, byte[] centralDirectory, byte[] endOfCentralDirectory) {
    }

    private final List<Entry> entries = new ArrayList<>();

    /** Adds {@code name}, stored uncompressed (aligned) or deflated. */
    void add(String name, byte[] data, boolean stored) {
        for (Entry e : entries) {
            if (e.name().equals(name)) {
                throw new IllegalArgumentException("two entries named " + name);
            }
        }
        entries.add(new Entry(name, data, stored));
    }

    /** The archive's bytes, split where the signing block goes. */
    Parts write() {
        ByteArrayOutputStream body = new ByteArrayOutputStream();
        ByteArrayOutputStream central = new ByteArrayOutputStream();
        for (Entry e : entries) {
            byte[] name = e.name().getBytes(StandardCharsets.UTF_8);
            CRC32 crc = new CRC32();
            crc.update(e.data());
            byte[] content = e.stored() ? e.data() : deflate(e.data());
            int method = e.stored() ? 0 : 8;
            int offset = body.size();
            int padding = 0;
            if (e.stored()) {
                int dataStart = offset + 30 + name.length;
                padding = (ALIGNMENT - dataStart % ALIGNMENT) % ALIGNMENT;
            }
            ByteBuffer local = little(30 + name.length + padding);
            local.putInt(LOCAL_HEADER).putShort((short) 20).putShort((short) UTF8_NAMES).putShort((short) method)
                    .putShort((short) DOS_TIME).putShort((short) DOS_DATE).putInt((int) crc.getValue())
                    .putInt(content.length).putInt(e.data().length).putShort((short) name.length)
                    .putShort((short) padding).put(name);
            body.writeBytes(local.array());
            body.writeBytes(content);

            ByteBuffer header = little(46 + name.length);
            header.putInt(CENTRAL_HEADER).putShort((short) 20).putShort((short) 20).putShort((short) UTF8_NAMES)
                    .putShort((short) method).putShort((short) DOS_TIME).putShort((short) DOS_DATE)
                    .putInt((int) crc.getValue()).putInt(content.length).putInt(e.data().length)
                    .putShort((short) name.length).putShort((short) 0).putShort((short) 0)
                    .putShort((short) 0).putShort((short) 0).putInt(0).putInt(offset).put(name);
            central.writeBytes(header.array());
        }
        ByteBuffer end = little(22);
        end.putInt(END_OF_CENTRAL_DIRECTORY).putShort((short) 0).putShort((short) 0)
                .putShort((short) entries.size()).putShort((short) entries.size()).putInt(central.size())
                .putInt(body.size()).putShort((short) 0);
        return new Parts(body.toByteArray(), central.toByteArray(), end.array());
    }

    /** The offset of the central directory field in the end-of-central-directory record. */
    static final int CENTRAL_DIRECTORY_OFFSET_FIELD = 16;

    private static byte[] deflate(byte[] data) {
        Deflater deflater = new Deflater(Deflater.BEST_COMPRESSION, true);
        try {
            deflater.setInput(data);
            deflater.finish();
            ByteArrayOutputStream out = new ByteArrayOutputStream(data.length / 2 + 64);
            byte[] buffer = new byte[65536];
            while (!deflater.finished()) {
                int n = deflater.deflate(buffer);
                out.write(buffer, 0, n);
            }
            return out.toByteArray();
        } finally {
            deflater.end();
        }
    }

    static ByteBuffer little(int size) {
        return ByteBuffer.allocate(size).order(ByteOrder.LITTLE_ENDIAN);
    }
}
