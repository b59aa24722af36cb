package org.starl.cli.apk;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.security.GeneralSecurityException;
import java.security.MessageDigest;
import java.util.Base64;
import java.util.LinkedHashMap;
import java.util.Map;
import org.bouncycastle.cert.jcajce.JcaCertStore;
import org.bouncycastle.cms.CMSException;
import org.bouncycastle.cms.CMSProcessableByteArray;
import org.bouncycastle.cms.CMSSignedDataGenerator;
import org.bouncycastle.cms.jcajce.JcaSignerInfoGeneratorBuilder;
import org.bouncycastle.operator.OperatorCreationException;
import org.bouncycastle.operator.jcajce.JcaContentSignerBuilder;
import org.bouncycastle.operator.jcajce.JcaDigestCalculatorProviderBuilder;

/**
 * JAR signing (APK signature scheme v1), for tools and phones that read no v2 signature:
 * {@code META-INF/MANIFEST.MF} with each entry's SHA-256, {@code META-INF/CERT.SF} with the
 * digest of the manifest and of each of its sections (and {@code X-Android-APK-Signed: 2},
 * which tells a v2-aware verifier to reject the APK if its v2 signature was stripped), and
 * {@code META-INF/CERT.RSA}: a detached PKCS#7 signature of {@code CERT.SF} without signed
 * attributes, as {@code jarsigner} writes it.
 */
final class SchemeV1 {
    private static final int LINE_BYTES = 72;

    private SchemeV1() {
    }

    /** The three signature files, by name, for the entries {@code entries} (name to bytes). */
    static Map<String, byte[]> signatureFiles(Map<String, byte[]> entries, SigningKey key)
            throws GeneralSecurityException {
        ByteArrayOutputStream manifest = new ByteArrayOutputStream();
        manifest.writeBytes(attribute("Manifest-Version", "1.0"));
        manifest.writeBytes(attribute("Created-By", "StarL"));
        manifest.writeBytes(newline());
        ByteArrayOutputStream signatureFile = new ByteArrayOutputStream();
        Map<String, byte[]> sections = new LinkedHashMap<>();
        for (Map.Entry<String, byte[]> entry : entries.entrySet()) {
            ByteArrayOutputStream section = new ByteArrayOutputStream();
            section.writeBytes(attribute("Name", entry.getKey()));
            section.writeBytes(attribute("SHA-256-Digest", base64(sha256(entry.getValue()))));
            section.writeBytes(newline());
            sections.put(entry.getKey(), section.toByteArray());
            manifest.writeBytes(section.toByteArray());
        }
        byte[] manifestBytes = manifest.toByteArray();
        signatureFile.writeBytes(attribute("Signature-Version", "1.0"));
        signatureFile.writeBytes(attribute("Created-By", "StarL"));
        signatureFile.writeBytes(attribute("SHA-256-Digest-Manifest", base64(sha256(manifestBytes))));
        signatureFile.writeBytes(attribute("X-Android-APK-Signed", "2"));
        signatureFile.writeBytes(newline());
        for (Map.Entry<String, byte[]> section : sections.entrySet()) {
            signatureFile.writeBytes(attribute("Name", section.getKey()));
            signatureFile.writeBytes(attribute("SHA-256-Digest", base64(sha256(section.getValue()))));
            signatureFile.writeBytes(newline());
        }
        byte[] sf = signatureFile.toByteArray();
        Map<String, byte[]> files = new LinkedHashMap<>();
        files.put("META-INF/MANIFEST.MF", manifestBytes);
        files.put("META-INF/CERT.SF", sf);
        files.put("META-INF/CERT." + key.blockExtension(), pkcs7(sf, key));
        return files;
    }

    private static byte[] pkcs7(byte[] signatureFile, SigningKey key) throws GeneralSecurityException {
        try {
            CMSSignedDataGenerator generator = new CMSSignedDataGenerator();
            generator.addSignerInfoGenerator(new JcaSignerInfoGeneratorBuilder(
                    new JcaDigestCalculatorProviderBuilder().build()).setDirectSignature(true)
                    .build(new JcaContentSignerBuilder(key.signatureAlgorithm()).build(key.privateKey()),
                            key.certificate()));
            generator.addCertificates(new JcaCertStore(java.util.Collections.singletonList(key.certificate())));
            return generator.generate(new CMSProcessableByteArray(signatureFile), false).getEncoded("DER");
        } catch (OperatorCreationException | CMSException | IOException e) {
            throw new GeneralSecurityException("cannot make the JAR signature: " + e.getMessage(), e);
        }
    }

    /** {@code name: value}, wrapped at 72 bytes with continuation lines that start with a space. */
    private static byte[] attribute(String name, String value) {
        byte[] line = (name + ": " + value).getBytes(StandardCharsets.UTF_8);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int start = 0;
        int room = LINE_BYTES;
        while (line.length - start > room) {
            int end = start + room;
            while ((line[end] & 0xC0) == 0x80) {
                end--; // never split a UTF-8 character
            }
            out.write(line, start, end - start);
            out.writeBytes(newline());
            out.write(' ');
            start = end;
            room = LINE_BYTES - 1;
        }
        out.write(line, start, line.length - start);
        out.writeBytes(newline());
        return out.toByteArray();
    }

    private static byte[] newline() {
        return new byte[] {'\r', '\n'};
    }

    private static byte[] sha256(byte[] data) throws GeneralSecurityException {
        return MessageDigest.getInstance("SHA-256").digest(data);
    }

    private static String base64(byte[] data) {
        return Base64.getEncoder().encodeToString(data);
    }
}
