package org.starl.cli.apk;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.security.GeneralSecurityException;
import java.security.MessageDigest;
import java.security.Signature;

/**
 * APK Signature Scheme v2, from its public specification: a whole-file signature in an APK
 * Signing Block placed between the zip entries and the central directory.
 *
 * <ul>
 *   <li>The digest: each of the three parts (the entries, the central directory, the
 *       end-of-central-directory record with its central directory offset pointing at the
 *       signing block) is cut into 1 MiB chunks; each chunk's SHA-256 is taken over
 *       {@code 0xa5}, its length (uint32) and its bytes; the APK's digest is the SHA-256 of
 *       {@code 0x5a}, the number of chunks (uint32) and the chunk digests in order.</li>
 *   <li>The signer: signed data (the digests, the certificate chain, no additional
 *       attributes), its signatures, and the public key (SubjectPublicKeyInfo), every
 *       sequence and field prefixed by its uint32 length.</li>
 *   <li>The block: its size (uint64), the ID-value pairs each prefixed by a uint64 length (the
 *       v2 signers under ID {@code 0x7109871a}), the size again and the magic
 *       {@code "APK Sig Block 42"}.</li>
 * </ul>
 * Every number is little-endian.
 */
final class SchemeV2 {
    static final int BLOCK_ID = 0x7109871a;
    static final byte[] MAGIC = "APK Sig Block 42".getBytes(StandardCharsets.US_ASCII);
    private static final int CHUNK_BYTES = 1 << 20;

    private SchemeV2() {
    }

    /** The signed APK: {@code zip} with a signing block before its central directory. */
    static byte[] sign(ZipLayout.Parts zip, SigningKey key) throws GeneralSecurityException {
        byte[] digest = digest(zip.entries(), zip.centralDirectory(), zip.endOfCentralDirectory());
        int algorithm = key.v2Algorithm();

        byte[] digests = sequence(lengthPrefixed(concat(u32(algorithm), lengthPrefixed(digest))));
        byte[] certificates = sequence(lengthPrefixed(key.certificate().getEncoded()));
        byte[] signedData = concat(digests, certificates, u32(0));

        Signature signature = Signature.getInstance(key.signatureAlgorithm());
        signature.initSign(key.privateKey());
        signature.update(signedData);
        byte[] signatures = sequence(lengthPrefixed(concat(u32(algorithm), lengthPrefixed(signature.sign()))));
        byte[] signer = concat(lengthPrefixed(signedData), signatures,
                lengthPrefixed(key.certificate().getPublicKey().getEncoded()));
        byte[] value = sequence(lengthPrefixed(signer));

        byte[] block = signingBlock(value);
        ByteBuffer end = ByteBuffer.wrap(zip.endOfCentralDirectory().clone()).order(java.nio.ByteOrder.LITTLE_ENDIAN);
        end.putInt(ZipLayout.CENTRAL_DIRECTORY_OFFSET_FIELD, zip.entries().length + block.length);
        return concat(zip.entries(), block, zip.centralDirectory(), end.array());
    }

    /** The top-level digest of the three parts (the end record as it reads before the block is inserted). */
    static byte[] digest(byte[]... parts) throws GeneralSecurityException {
        MessageDigest chunkDigest = MessageDigest.getInstance("SHA-256");
        ByteArrayOutputStream digests = new ByteArrayOutputStream();
        int chunks = 0;
        for (byte[] part : parts) {
            for (int start = 0; start < part.length; start += CHUNK_BYTES) {
                int length = Math.min(CHUNK_BYTES, part.length - start);
                chunkDigest.update((byte) 0xa5);
                chunkDigest.update(u32(length));
                chunkDigest.update(part, start, length);
                digests.writeBytes(chunkDigest.digest());
                chunks++;
            }
        }
        MessageDigest top = MessageDigest.getInstance("SHA-256");
        top.update((byte) 0x5a);
        top.update(u32(chunks));
        top.update(digests.toByteArray());
        return top.digest();
    }

    private static byte[] signingBlock(byte[] v2Value) {
        long pairLength = 4L + v2Value.length;
        long size = 8 + pairLength + 8 + MAGIC.length;
        ByteBuffer b = ZipLayout.little((int) (8 + size));
        b.putLong(size).putLong(pairLength).putInt(BLOCK_ID).put(v2Value).putLong(size).put(MAGIC);
        return b.array();
    }

    /** The items, each already length-prefixed, as one length-prefixed sequence. */
    private static byte[] sequence(byte[]... items) {
        return lengthPrefixed(concat(items));
    }

    private static byte[] lengthPrefixed(byte[] data) {
        return concat(u32(data.length), data);
    }

    private static byte[] u32(int value) {
        return ZipLayout.little(4).putInt(value).array();
    }

    private static byte[] concat(byte[]... parts) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        for (byte[] part : parts) {
            out.writeBytes(part);
        }
        return out.toByteArray();
    }
}
