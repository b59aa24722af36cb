package org.starl.runtime.net;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Objects;
import javax.crypto.spec.SecretKeySpec;

/**
 * The secret shared by the robots of one group: the HMAC-SHA256 key that authenticates
 * every frame. Immutable; its bytes are never shown by {@link #toString()}.
 */
public final class GroupKey {
    /** The shortest key accepted: 128 bits, the strength of the truncated tag. */
    public static final int MIN_KEY_BYTES = 16;

    private final byte[] secret;

    private GroupKey(byte[] secret) {
        this.secret = secret;
    }

    /**
     * A key made of {@code secret}, which is copied.
     *
     * @throws IllegalArgumentException if it is shorter than {@link #MIN_KEY_BYTES}
     */
    public static GroupKey of(byte[] secret) {
        Objects.requireNonNull(secret, "secret");
        if (secret.length < MIN_KEY_BYTES) {
            throw new IllegalArgumentException(
                    "a group key needs at least " + MIN_KEY_BYTES + " bytes, got " + secret.length);
        }
        return new GroupKey(secret.clone());
    }

    /**
     * The key every robot configured with {@code passphrase} derives: SHA-256 of its UTF-8
     * bytes. A plain hash, not a slow password KDF: the passphrase should be long and random,
     * since anyone who captures a frame can test guesses offline.
     */
    public static GroupKey fromPassphrase(String passphrase) {
        Objects.requireNonNull(passphrase, "passphrase");
        try {
            return new GroupKey(MessageDigest.getInstance("SHA-256").digest(passphrase.getBytes(StandardCharsets.UTF_8)));
        } catch (NoSuchAlgorithmException e) {
            // Every Java platform and Android must provide SHA-256.
            throw new IllegalStateException("SHA-256 is not available", e);
        }
    }

    /** The key in the form javax.crypto takes. */
    SecretKeySpec hmacKey(String algorithm) {
        return new SecretKeySpec(secret, algorithm);
    }

    @Override
    public String toString() {
        return "GroupKey[" + secret.length + " bytes, redacted]";
    }
}
