package org.starl.runtime.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class GroupKeyTest {
    /** SHA-256("abc"), FIPS 180-2 appendix B.1. */
    private static final String SHA256_OF_ABC = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";

    private static byte[] hex(String digits) {
        byte[] bytes = new byte[digits.length() / 2];
        for (int i = 0; i < bytes.length; i++) {
            bytes[i] = (byte) Integer.parseInt(digits.substring(2 * i, 2 * i + 2), 16);
        }
        return bytes;
    }

    @Test
    void aPassphraseKeyIsTheSha256OfItsUtf8Bytes() {
        FrameCodec byPassphrase = new FrameCodec(1, GroupKey.fromPassphrase("abc"), 1);
        FrameCodec byBytes = new FrameCodec(1, GroupKey.of(hex(SHA256_OF_ABC)), 2);
        byte[] datagram = byPassphrase.encode(MessageKind.DSM_UPDATE, 1, new byte[] {1});
        assertThat(byBytes.decode(datagram)).isInstanceOf(DecodeResult.Accepted.class);
    }

    @Test
    void aKeyCopiesItsBytes() {
        byte[] secret = new byte[16];
        GroupKey key = GroupKey.of(secret);
        byte[] datagram = new FrameCodec(1, key, 1).encode(MessageKind.DSM_UPDATE, 1, new byte[0]);
        secret[0] = 1;
        assertThat(new FrameCodec(1, key, 2).decode(datagram)).isInstanceOf(DecodeResult.Accepted.class);
    }

    @Test
    void shortKeysAreRefused() {
        assertThatThrownBy(() -> GroupKey.of(new byte[15])).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("16");
    }

    @Test
    void theSecretIsNeverPrinted() {
        GroupKey key = GroupKey.of(hex(SHA256_OF_ABC));
        assertThat(key.toString()).doesNotContain("ba78").doesNotContain("-70").contains("redacted");
    }
}
