package org.starl.cli.apk;

import java.io.IOException;
import java.io.OutputStream;
import java.math.BigInteger;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.security.GeneralSecurityException;
import java.security.KeyPair;
import java.security.KeyPairGenerator;
import java.security.KeyStore;
import java.security.PrivateKey;
import java.security.SecureRandom;
import java.security.UnrecoverableKeyException;
import java.security.cert.Certificate;
import java.security.cert.X509Certificate;
import java.security.interfaces.ECKey;
import java.security.interfaces.RSAKey;
import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.Date;
import org.bouncycastle.asn1.x500.X500Name;
import org.bouncycastle.cert.X509CertificateHolder;
import org.bouncycastle.cert.jcajce.JcaX509CertificateConverter;
import org.bouncycastle.cert.jcajce.JcaX509v3CertificateBuilder;
import org.bouncycastle.operator.OperatorCreationException;
import org.bouncycastle.operator.jcajce.JcaContentSignerBuilder;

/**
 * The key an APK is signed with and its certificate: RSA (signature algorithm
 * RSASSA-PKCS1-v1_5 with SHA-256, v2 id {@code 0x0103}) or EC (ECDSA with SHA-256, v2 id
 * {@code 0x0201}).
 *
 * @param privateKey  the signing key
 * @param certificate its certificate, the one the phone remembers the app by
 */
public record SigningKey(PrivateKey privateKey, X509Certificate certificate) {
    /** The debug key's alias and password, as the Android tools spell them. */
    public static final String DEBUG_ALIAS = "androiddebugkey";
    static final char[] DEBUG_PASSWORD = "android".toCharArray();

    /** The APK Signature Scheme v2 algorithm id. */
    int v2Algorithm() {
        return isRsa() ? 0x0103 : 0x0201;
    }

    /** The JCA name of the signature algorithm. */
    String signatureAlgorithm() {
        return isRsa() ? "SHA256withRSA" : "SHA256withECDSA";
    }

    /** The extension of the JAR signature's block file: {@code RSA} or {@code EC}. */
    String blockExtension() {
        return isRsa() ? "RSA" : "EC";
    }

    private boolean isRsa() {
        return privateKey instanceof RSAKey;
    }

    /**
     * The key {@code alias} of the keystore {@code file} (PKCS#12 or JKS).
     *
     * @throws KeyException saying what is wrong, naming the file and the alias
     */
    public static SigningKey load(Path file, String alias, char[] storePassword, char[] keyPassword) throws KeyException {
        KeyStore store;
        try {
            store = KeyStore.getInstance(file.toFile(), storePassword);
        } catch (IOException e) {
            boolean password = e.getCause() instanceof UnrecoverableKeyException
                    || String.valueOf(e.getMessage()).contains("password");
            throw new KeyException(file + ": " + (password ? "wrong keystore password" : "cannot read the keystore ("
                    + e.getMessage() + ")"));
        } catch (GeneralSecurityException e) {
            throw new KeyException(file + ": not a keystore (" + e.getMessage() + ")");
        }
        try {
            if (!store.containsAlias(alias)) {
                throw new KeyException(file + ": no key named '" + alias + "' (it holds: "
                        + String.join(", ", java.util.Collections.list(store.aliases())) + ")");
            }
            if (!store.isKeyEntry(alias)) {
                throw new KeyException(file + ": '" + alias + "' is a certificate, not a private key");
            }
            java.security.Key key = store.getKey(alias, keyPassword);
            Certificate certificate = store.getCertificate(alias);
            if (!(key instanceof PrivateKey privateKey) || !(certificate instanceof X509Certificate x509)) {
                throw new KeyException(file + ": '" + alias + "' holds no private key with an X.509 certificate");
            }
            if (!(key instanceof RSAKey) && !(key instanceof ECKey)) {
                throw new KeyException(file + ": '" + alias + "' is a " + key.getAlgorithm()
                        + " key; an APK is signed with an RSA or EC key");
            }
            return new SigningKey(privateKey, x509);
        } catch (UnrecoverableKeyException e) {
            throw new KeyException(file + ": wrong password for the key '" + alias + "'");
        } catch (GeneralSecurityException e) {
            throw new KeyException(file + ": cannot read the key '" + alias + "' (" + e.getMessage() + ")");
        }
    }

    /**
     * The debug key kept in {@code file}: read if the file exists, else made (RSA 2048, a
     * self-signed certificate valid for 30 years, subject {@code CN=StarL Debug, O=StarL, C=US}) and written
     * there as PKCS#12 with alias {@value #DEBUG_ALIAS} and password {@code android}. The same
     * key signs every later build, so the phone takes each as an update of the last.
     */
    public static SigningKey debugKey(Path file) throws KeyException, IOException {
        if (Files.exists(file)) {
            return load(file, DEBUG_ALIAS, DEBUG_PASSWORD, DEBUG_PASSWORD);
        }
        try {
            KeyPairGenerator generator = KeyPairGenerator.getInstance("RSA");
            generator.initialize(2048, new SecureRandom());
            KeyPair pair = generator.generateKeyPair();
            X509Certificate certificate = selfSigned(pair, "C=US,O=StarL,CN=StarL Debug");
            KeyStore store = KeyStore.getInstance("PKCS12");
            store.load(null, null);
            store.setKeyEntry(DEBUG_ALIAS, pair.getPrivate(), DEBUG_PASSWORD, new Certificate[] {certificate});
            Path parent = file.toAbsolutePath().getParent();
            Files.createDirectories(parent);
            Path partial = Files.createTempFile(parent, "debug", ".keystore.part");
            try (OutputStream out = Files.newOutputStream(partial)) {
                store.store(out, DEBUG_PASSWORD);
            }
            Files.move(partial, file, StandardCopyOption.ATOMIC_MOVE);
            return new SigningKey(pair.getPrivate(), certificate);
        } catch (GeneralSecurityException | OperatorCreationException e) {
            throw new KeyException("cannot make the debug key " + file + " (" + e.getMessage() + ")");
        }
    }

    private static X509Certificate selfSigned(KeyPair pair, String subject)
            throws OperatorCreationException, GeneralSecurityException {
        X500Name name = new X500Name(subject);
        Instant now = Instant.now();
        byte[] serial = new byte[8];
        new SecureRandom().nextBytes(serial);
        X509CertificateHolder holder = new JcaX509v3CertificateBuilder(name, new BigInteger(1, serial),
                Date.from(now.minus(1, ChronoUnit.DAYS)), Date.from(now.plus(30 * 365, ChronoUnit.DAYS)), name,
                pair.getPublic()).build(new JcaContentSignerBuilder("SHA256withRSA").build(pair.getPrivate()));
        return new JcaX509CertificateConverter().getCertificate(holder);
    }

    /** A key that cannot be used, with a message for the user. */
    public static final class KeyException extends Exception {
        private static final long serialVersionUID = 1L;

        public KeyException(String message) {
            super(message);
        }
    }
}
