package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.security.MessageDigest;
import java.security.cert.Certificate;
import java.util.HexFormat;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.cli.apk.SigningKey;

/**
 * {@code starl android race.jar -o race.apk} makes an APK that Android's own tools accept:
 * apksigner verifies its v1 and v2 signatures, aapt reads the manifest as intended, zipalign
 * finds it aligned, dexdump reads its classes.dex. The debug key lives in a temporary folder.
 */
class ApkTest {
    @TempDir
    static Path dir;
    static Path apk;
    static Path debugKeystore;

    @BeforeAll
    static void buildTheRace() throws IOException {
        Path jar = RunEndToEndTest.compileRace(dir);
        apk = dir.resolve("race.apk");
        debugKeystore = dir.resolve("home/.starl/debug.keystore");
        Result result = android(jar.toString(), "-o", apk.toString(), "--debug-keystore", debugKeystore.toString());
        assertThat(result.code).as(result.err).isZero();
        assertThat(result.out).contains("wrote " + apk + ": org.starl.apps.waypointrace")
                .contains("API level 26 to 35").contains("adb install");
        assertThat(result.err).contains("made a debug key in " + debugKeystore);
        assertThat(debugKeystore).exists();
    }

    @Test
    void apksignerVerifiesTheV1AndV2Signatures() throws Exception {
        String out = AndroidTools.run("apksigner", "verify", "--verbose", "--print-certs", apk.toString());
        assertThat(out).contains("Verifies").contains("Verified using v2 scheme (APK Signature Scheme v2): true")
                .contains("Signer #1 certificate DN: CN=StarL Debug, O=StarL, C=US");
        // For API 26 apksigner does not need v1; asked to check for older phones, it verifies v1 too.
        String old = AndroidTools.run("apksigner", "verify", "--verbose", "--min-sdk-version", "18", apk.toString());
        assertThat(old).contains("Verified using v1 scheme (JAR signing): true")
                .contains("Verified using v2 scheme (APK Signature Scheme v2): true");
    }

    @Test
    void aaptReadsPackageSdkLevelsPermissionsAndActivity() throws Exception {
        String badging = AndroidTools.run("aapt", "dump", "badging", apk.toString());
        assertThat(badging).contains("package: name='org.starl.apps.waypointrace' versionCode='1'")
                .contains("sdkVersion:'26'")
                .contains("targetSdkVersion:'35'")
                .contains("uses-permission: name='android.permission.INTERNET'\n")
                .contains("uses-permission: name='android.permission.ACCESS_NETWORK_STATE'\n")
                .contains("uses-permission: name='android.permission.BLUETOOTH' maxSdkVersion='30'\n")
                .contains("uses-permission: name='android.permission.BLUETOOTH_ADMIN' maxSdkVersion='30'\n")
                .contains("uses-permission: name='android.permission.BLUETOOTH_CONNECT'\n")
                .contains("uses-permission: name='android.permission.FOREGROUND_SERVICE'\n")
                .contains("uses-permission: name='android.permission.FOREGROUND_SERVICE_CONNECTED_DEVICE'\n")
                .contains("uses-permission: name='android.permission.POST_NOTIFICATIONS'\n")
                .contains("launchable-activity: name='org.starl.platforms.android.app.StarlActivity'  label='WaypointRace'");
    }

    @Test
    void aaptReadsTheServiceOfConnectedDeviceTypeTheTraceProviderAndTheProgram() throws Exception {
        String tree = AndroidTools.run("aapt", "dump", "xmltree", apk.toString(), "AndroidManifest.xml");
        String service = tree.substring(tree.indexOf("E: service"), tree.indexOf("E: provider"));
        assertThat(service)
                .contains("A: android:name(0x01010003)=\"org.starl.platforms.android.app.RobotService\"")
                .contains("A: android:exported(0x01010010)=(type 0x12)0x0")
                .contains("A: android:foregroundServiceType(0x01010599)=(type 0x11)0x10");
        // Not exported: other apps read a trace only through the URI grant of the Share intent.
        String provider = tree.substring(tree.indexOf("E: provider"));
        assertThat(provider)
                .contains("A: android:name(0x01010003)=\"org.starl.platforms.android.app.TraceProvider\"")
                .contains("A: android:exported(0x01010010)=(type 0x12)0x0")
                .contains("A: android:authorities(0x01010018)=\"org.starl.apps.waypointrace.traces\"")
                .contains("A: android:grantUriPermissions(0x0101001b)=(type 0x12)0xffffffff");
        assertThat(tree).contains("A: android:exported(0x01010010)=(type 0x12)0xffffffff")
                .contains("A: android:value(0x01010024)=\"org.starl.apps.WaypointRace\"")
                .contains("A: android:minSdkVersion(0x0101020c)=(type 0x10)0x1a")
                .contains("A: android:targetSdkVersion(0x01010270)=(type 0x10)0x23");
    }

    @Test
    void everyAttributeOfTheManifestHasTheFrameworksResourceId() throws Exception {
        // aapt prints an attribute's name from the manifest's own strings, not from its id, so the ids are held here
        // to android.R.attr of the API stubs the app compiles against. Those are API 16's: foregroundServiceType
        // (API 29) is not among them and is checked by the service's test alone.
        Path stubs = Path.of(System.getProperty("user.home"), ".m2", "repository", "com", "google", "android",
                "android", "4.1.1.4", "android-4.1.1.4.jar");
        assertThat(stubs).as("the Android API stubs that platforms/android compiles against").exists();
        String tree = AndroidTools.run("aapt", "dump", "xmltree", apk.toString(), "AndroidManifest.xml");
        Map<String, Integer> ids = new TreeMap<>();
        Matcher attribute = Pattern.compile("A: android:(\\w+)\\(0x([0-9a-f]{8})\\)").matcher(tree);
        while (attribute.find()) {
            ids.put(attribute.group(1), Integer.parseUnsignedInt(attribute.group(2), 16));
        }
        assertThat(ids).containsKeys("name", "label", "exported", "authorities", "grantUriPermissions", "value",
                "minSdkVersion", "targetSdkVersion", "maxSdkVersion", "versionCode", "versionName", "allowBackup");
        Set<String> newer = new TreeSet<>();
        try (URLClassLoader loader = new URLClassLoader(new URL[] {stubs.toUri().toURL()}, null)) {
            Class<?> attr = Class.forName("android.R$attr", false, loader);
            for (Map.Entry<String, Integer> id : ids.entrySet()) {
                try {
                    int framework = attr.getField(id.getKey()).getInt(null);
                    assertThat(String.format("0x%08x", id.getValue())).as("android:" + id.getKey() + " in the manifest")
                            .isEqualTo(String.format("0x%08x", framework));
                } catch (NoSuchFieldException notInApi16) {
                    newer.add(id.getKey());
                }
            }
        }
        assertThat(newer).containsExactly("foregroundServiceType");
    }

    @Test
    void zipalignFindsItAligned() throws Exception {
        String out = AndroidTools.run("zipalign", "-c", "-v", "4", apk.toString());
        assertThat(out).contains("classes.dex (OK)").contains("Verification successful");
        try (ZipFile zip = new ZipFile(apk.toFile())) {
            assertThat(zip.getEntry("classes.dex").getMethod()).as("classes.dex is stored, so alignment counts")
                    .isEqualTo(ZipEntry.STORED);
        }
    }

    @Test
    void dexdumpReadsTheProgramTheRuntimeAndTheApp() throws Exception {
        Path dex = dir.resolve("classes.dex");
        try (ZipFile zip = new ZipFile(apk.toFile()); InputStream in = zip.getInputStream(zip.getEntry("classes.dex"))) {
            Files.copy(in, dex, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        }
        String header = AndroidTools.run("dexdump", "-f", dex.toString());
        assertThat(header).contains("magic               : 'dex\\n0");
        String classes = AndroidTools.run("dexdump", dex.toString());
        assertThat(classes).contains("Class descriptor  : 'Lorg/starl/apps/WaypointRace;'")
                .contains("Class descriptor  : 'Lorg/starl/platforms/android/app/StarlActivity;'")
                .contains("Superclass        : 'Landroid/app/Activity;'")
                .contains("Class descriptor  : 'Lorg/starl/platforms/android/app/RobotService;'")
                .contains("Superclass        : 'Landroid/app/Service;'")
                .contains("Class descriptor  : 'Lorg/starl/platforms/android/app/TraceProvider;'")
                .contains("Superclass        : 'Landroid/content/ContentProvider;'")
                .contains("Class descriptor  : 'Lorg/starl/platforms/android/app/RobotSession;'")
                .contains("Class descriptor  : 'Lorg/starl/runtime/RobotRuntime;'")
                .contains("Class descriptor  : 'Lorg/starl/platforms/irobotcreate/driver/CreateDriver;'")
                .contains("Class descriptor  : 'Lorg/starl/platforms/irobotcreate/driver/CreateMotionDriver;'")
                .doesNotContain("Lorg/starl/platforms/fakes/");
    }

    @Test
    void theDebugKeyIsKeptForTheNextBuild() throws Exception {
        byte[] keystore = Files.readAllBytes(debugKeystore);
        SigningKey again = SigningKey.debugKey(debugKeystore);
        assertThat(Files.readAllBytes(debugKeystore)).as("the kept key is read, not made anew").isEqualTo(keystore);
        String digest = HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256")
                .digest(again.certificate().getEncoded()));
        assertThat(certificateDigest(apk)).endsWith(": " + digest);
    }

    @Test
    void aKeyOfTheUsersKeystoreSignsWithThePasswordFromAFile() throws Exception {
        Path keystore = labKeystore("lab", "s3cret");
        Path password = dir.resolve("password.txt");
        Files.writeString(password, "s3cret\n");
        Path signed = dir.resolve("lab.apk");
        Result result = android(dir.resolve("waypoint-race.jar").toString(), "-o", signed.toString(),
                "--keystore", keystore.toString(), "--key-alias", "lab", "--ks-pass", "file:" + password);
        assertThat(result.code).as(result.err).isZero();
        String out = AndroidTools.run("apksigner", "verify", "--verbose", "--print-certs", signed.toString());
        assertThat(out).contains("Verified using v2 scheme (APK Signature Scheme v2): true")
                .contains("Signer #1 certificate DN: CN=StarL Debug");
        String digest = certificateDigest(apk);
        assertThat(out).contains(digest.substring(digest.indexOf(": ")));
    }

    @Test
    void aWrongPasswordOrAliasIsBadInputNamingTheKeystore() throws Exception {
        Path keystore = labKeystore("lab", "s3cret");
        Path password = dir.resolve("wrong.txt");
        Files.writeString(password, "guess\n");
        String jar = dir.resolve("waypoint-race.jar").toString();
        Result wrong = android(jar, "-o", dir.resolve("x.apk").toString(), "--keystore", keystore.toString(),
                "--key-alias", "lab", "--ks-pass", "file:" + password);
        assertThat(wrong.code).isEqualTo(StarlCommand.EXIT_BAD_INPUT);
        assertThat(wrong.err).contains(keystore + ": wrong keystore password");
        Path right = dir.resolve("right.txt");
        Files.writeString(right, "s3cret\n");
        Result alias = android(jar, "-o", dir.resolve("x.apk").toString(), "--keystore", keystore.toString(),
                "--key-alias", "robot", "--ks-pass", "file:" + right);
        assertThat(alias.code).isEqualTo(StarlCommand.EXIT_BAD_INPUT);
        assertThat(alias.err).contains(keystore + ": no key named 'robot' (it holds: lab)");
        Result noPassword = android(jar, "-o", dir.resolve("x.apk").toString(), "--keystore", keystore.toString(),
                "--key-alias", "lab", "--ks-pass", "env:STARL_TEST_NO_SUCH_VARIABLE");
        assertThat(noPassword.code).isEqualTo(StarlCommand.EXIT_USAGE);
        assertThat(noPassword.err).contains("--ks-pass env:STARL_TEST_NO_SUCH_VARIABLE: the environment variable is not set");
        assertThat(dir.resolve("x.apk")).doesNotExist();
    }

    @Test
    void anOutputThatIsNeitherApkNorJarIsAUsageError() {
        Result result = android(dir.resolve("waypoint-race.jar").toString(), "-o", dir.resolve("race.zip").toString(),
                "--debug-keystore", debugKeystore.toString());
        assertThat(result.code).isEqualTo(StarlCommand.EXIT_USAGE);
        assertThat(result.err).contains("the name must end in .apk (or .jar for the dex jar)");
    }

    /** The debug key copied into a keystore of the user's kind: another alias and password. */
    private static Path labKeystore(String alias, String password) throws Exception {
        KeyStore debug = KeyStore.getInstance(debugKeystore.toFile(), "android".toCharArray());
        KeyStore lab = KeyStore.getInstance("PKCS12");
        lab.load(null, null);
        lab.setKeyEntry(alias, debug.getKey("androiddebugkey", "android".toCharArray()), password.toCharArray(),
                new Certificate[] {debug.getCertificate("androiddebugkey")});
        Path file = dir.resolve("lab.p12");
        try (OutputStream out = Files.newOutputStream(file)) {
            lab.store(out, password.toCharArray());
        }
        return file;
    }

    private static String certificateDigest(Path signed) throws Exception {
        String out = AndroidTools.run("apksigner", "verify", "--print-certs", signed.toString());
        return out.lines().filter(l -> l.contains("certificate SHA-256 digest")).findFirst().orElseThrow();
    }

    private record Result(int code, String out, String err) {
    }

    private static Result android(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        picocli.CommandLine commandLine = StarlCommand.newCommandLine();
        commandLine.setOut(new PrintWriter(out, true));
        commandLine.setErr(new PrintWriter(err, true));
        String[] all = new String[args.length + 1];
        all[0] = "android";
        System.arraycopy(args, 0, all, 1, args.length);
        int code = commandLine.execute(all);
        return new Result(code, out.toString(), err.toString());
    }
}
