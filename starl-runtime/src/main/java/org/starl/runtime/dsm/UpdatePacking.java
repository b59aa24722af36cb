package org.starl.runtime.dsm;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.codec.ByteWriter;

/**
 * The packing of shared-memory entries into update payloads that each fit one datagram,
 * and back. The byte layout of an entry is {@link DsmMessages}'s; this class decides which
 * entries share a payload.
 */
final class UpdatePacking {
    /** Room kept in each payload for the header (the entry count). */
    private static final int HEADER_BYTES = 10;

    private UpdatePacking() {
    }

    /**
     * Packs {@code entries}, in their order, into as few payloads of at most
     * {@code maxPayloadBytes} as they fit; an entry never straddles two, and one too large for
     * any payload gets a payload of its own.
     */
    static List<byte[]> pack(List<DsmMessages.Entry> entries, int maxPayloadBytes) {
        List<byte[]> payloads = new ArrayList<>();
        int start = 0;
        while (start < entries.size()) {
            ByteWriter body = new ByteWriter(256);
            String previous = null;
            int end = start;
            while (end < entries.size()) {
                int before = body.size();
                DsmMessages.writeEntry(body, entries.get(end), previous);
                if (body.size() + HEADER_BYTES > maxPayloadBytes && end > start) {
                    body.truncate(before);
                    break;
                }
                previous = entries.get(end).key().name();
                end++;
            }
            ByteWriter payload = new ByteWriter(body.size() + HEADER_BYTES);
            DsmMessages.writeUpdateHeader(payload, end - start);
            payload.writeBytes(body.toByteArray());
            payloads.add(payload.toByteArray());
            start = end;
        }
        return payloads;
    }

    /**
     * The entries of one update payload, in order.
     *
     * @throws org.starl.runtime.codec.MalformedPayloadException if the payload is malformed
     */
    static List<DsmMessages.Entry> unpack(byte[] payload) {
        return DsmMessages.readUpdate(payload);
    }
}
