package org.starl.cli.apk;

import java.security.GeneralSecurityException;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * An APK made from its manifest and its dex code alone (no resources, no native code):
 * {@code AndroidManifest.xml} (deflated), {@code classes.dex} (stored, 4-byte aligned), the
 * JAR signature files, and an APK Signing Block with the v2 signature.
 */
public final class Apk {
    private Apk() {
    }

    /** The signed APK's bytes. */
    public static byte[] build(AppManifest manifest, byte[] classesDex, SigningKey key) throws GeneralSecurityException {
        Map<String, byte[]> contents = new LinkedHashMap<>();
        contents.put("AndroidManifest.xml", manifest.compile());
        contents.put("classes.dex", classesDex);
        Map<String, byte[]> signatures = SchemeV1.signatureFiles(contents, key);
        ZipLayout zip = new ZipLayout();
        for (Map.Entry<String, byte[]> file : signatures.entrySet()) {
            zip.add(file.getKey(), file.getValue(), false);
        }
        zip.add("AndroidManifest.xml", contents.get("AndroidManifest.xml"), false);
        zip.add("classes.dex", classesDex, true);
        return SchemeV2.sign(zip.write(), key);
    }
}
