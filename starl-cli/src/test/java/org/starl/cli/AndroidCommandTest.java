package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import java.util.zip.Adler32;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * {@code starl android} turns the waypoint race into a jar or an APK with a valid classes.dex,
 * which holds the runtime, the Create's driver and the phone app, and none of the fakes.
 */
class AndroidCommandTest {
    @TempDir
    Path dir;

    @Test
    void dexesTheRaceWithTheRuntimeAndTheCreatePlatform() throws IOException {
        Path jar = RunEndToEndTest.compileRace(dir);
        Path output = dir.resolve("race-android.jar");
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine commandLine = StarlCommand.newCommandLine();
        commandLine.setOut(new PrintWriter(out, true));
        commandLine.setErr(new PrintWriter(err, true));
        int code = commandLine.execute("android", jar.toString(), "-o", output.toString());
        assertThat(code).as(err.toString()).isZero();
        assertThat(out.toString()).contains("wrote " + output).contains("API level 26").contains("dalvikvm");
        try (JarFile result = new JarFile(output.toFile())) {
            assertThat(result.getManifest().getMainAttributes().getValue("StarL-Program")).isNotBlank();
            JarEntry entry = result.getJarEntry("classes.dex");
            assertThat(entry).as("classes.dex").isNotNull();
            byte[] dex;
            try (InputStream in = result.getInputStream(entry)) {
                dex = in.readAllBytes();
            }
            assertValidDex(dex);
            String text = new String(dex, java.nio.charset.StandardCharsets.ISO_8859_1);
            assertThat(text).contains("Lorg/starl/runtime/RobotRuntime;")
                    .contains("Lorg/starl/platforms/irobotcreate/driver/CreateDriver;")
                    .contains("Lorg/starl/platforms/irobotcreate/driver/CreateMotionDriver;")
                    .contains("Lorg/starl/platforms/android/SppLink;")
                    .contains("Lorg/starl/platforms/android/StarlAndroid;")
                    .contains("Lorg/starl/json/StrictJson;")
                    .contains("Lcom/fasterxml/jackson/databind/ObjectMapper;")
                    .contains("Lcom/fasterxml/jackson/core/JsonFactory;");
        }
    }

    @Test
    void theApkShipsTheCreatesDriverAndNoneOfTheFakes() throws IOException {
        Path jar = RunEndToEndTest.compileRace(dir);
        Path apk = dir.resolve("race.apk");
        StringWriter err = new StringWriter();
        CommandLine commandLine = StarlCommand.newCommandLine();
        commandLine.setOut(new PrintWriter(new StringWriter(), true));
        commandLine.setErr(new PrintWriter(err, true));
        int code = commandLine.execute("android", jar.toString(), "-o", apk.toString(), "--debug-keystore",
                dir.resolve("debug.keystore").toString());
        assertThat(code).as(err.toString()).isZero();
        byte[] dex;
        try (java.util.zip.ZipFile zip = new java.util.zip.ZipFile(apk.toFile());
             InputStream in = zip.getInputStream(zip.getEntry("classes.dex"))) {
            dex = in.readAllBytes();
        }
        assertValidDex(dex);
        // Every class the dex defines or names has its descriptor in the dex's string table.
        String text = new String(dex, java.nio.charset.StandardCharsets.ISO_8859_1);
        assertThat(text).contains("Lorg/starl/platforms/irobotcreate/driver/CreateDriver;")
                .contains("Lorg/starl/platforms/android/app/StarlActivity;")
                .doesNotContain("Lorg/starl/platforms/fakes/")
                .doesNotContain("FakeCreate").doesNotContain("FakeArDrone");
        DexBundle bundle = AndroidCommand.bundle(jar);
        Path classes = dir.resolve("classes.jar");
        bundle.writeJar(classes);
        try (JarFile file = new JarFile(classes.toFile())) {
            assertThat(file.stream().map(JarEntry::getName)).as("the classes dexed")
                    .noneMatch(name -> name.startsWith("org/starl/platforms/fakes/"))
                    .anyMatch(name -> name.startsWith("org/starl/platforms/irobotcreate/driver/"));
        }
    }

    @Test
    void everyShippedClassExistsAtApiLevel26() throws Exception {
        Path jar = RunEndToEndTest.compileRace(dir);
        // The very bundle starl android dexes, for the APK and the dex jar alike: program, runtime, platforms, app.
        DexBundle bundle = AndroidCommand.bundle(jar);
        Path classes = dir.resolve("classes.jar");
        bundle.writeJar(classes);
        java.util.Set<String> own = new java.util.HashSet<>();
        try (JarFile file = new JarFile(classes.toFile())) {
            file.stream().forEach(e -> own.add(e.getName().replace(".class", "")));
        }
        // D8 desugars records (docs/architecture.md), as the build's Animal Sniffer configuration says too.
        own.add("java/lang/Record");
        // Jackson's one reference beyond API level 26, guarded at run time: the two annotations of
        // java.beans (absent on Android) are named only by databind's Java7SupportImpl, which
        // Java7Support loads by name under a catch of Throwable, running without it where it cannot
        // link. Jackson's own Android check ignores exactly these two. Checked below: no other class names them.
        own.add("java/beans/ConstructorProperties");
        own.add("java/beans/Transient");
        java.io.ByteArrayOutputStream log = new java.io.ByteArrayOutputStream();
        Path signature = Path.of(System.getProperty("user.home"), ".m2", "repository", "net", "sf", "androidscents",
                "signature", "android-api-level-26", "8.0.0_r2", "android-api-level-26-8.0.0_r2.signature");
        org.junit.jupiter.api.Assumptions.assumeTrue(java.nio.file.Files.exists(signature),
                "the API level 26 signature is not in the local Maven repository: " + signature);
        try (InputStream in = java.nio.file.Files.newInputStream(signature)) {
            org.codehaus.mojo.animal_sniffer.SignatureChecker checker = new org.codehaus.mojo.animal_sniffer.SignatureChecker(
                    in, own, new org.codehaus.mojo.animal_sniffer.logging.PrintWriterLogger(new java.io.PrintStream(log, true)));
            checker.setSourcePath(java.util.List.of());
            checker.process(classes.toFile());
            assertThat(checker.isSignatureBroken()).as(log.toString()).isFalse();
        }
        assertThat(namingJavaBeans(classes)).containsExactly("com/fasterxml/jackson/databind/ext/Java7SupportImpl.class");
        assertThat(bundle.size()).isGreaterThan(100);
        assertThat(own).contains("org/starl/platforms/android/app/StarlActivity",
                "org/starl/platforms/android/app/RobotService", "org/starl/platforms/android/app/NewerApi");
    }

    /** The class files of {@code jar} whose constant pool names a class of {@code java.beans}. */
    private static java.util.List<String> namingJavaBeans(Path jar) throws IOException {
        java.util.List<String> naming = new java.util.ArrayList<>();
        try (JarFile file = new JarFile(jar.toFile())) {
            for (JarEntry entry : java.util.Collections.list(file.entries())) {
                try (InputStream in = file.getInputStream(entry)) {
                    if (new String(in.readAllBytes(), java.nio.charset.StandardCharsets.ISO_8859_1)
                            .contains("java/beans/")) {
                        naming.add(entry.getName());
                    }
                }
            }
        }
        return naming;
    }

    @Test
    void thePhonesConfigIsReadWhereJavaBeansIsMissing() throws Exception {
        // As on Android: the JSON toolkit, Jackson, the runtime and the phone's classes in a loader
        // that has no java.beans, so that Jackson's Java7SupportImpl cannot link.
        java.util.List<java.net.URL> urls = new java.util.ArrayList<>();
        for (Class<?> anchor : new Class<?>[] {org.starl.json.StrictJson.class,
            com.fasterxml.jackson.core.JsonFactory.class, com.fasterxml.jackson.databind.ObjectMapper.class,
            com.fasterxml.jackson.annotation.JsonProperty.class, org.starl.runtime.RobotRuntime.class,
            org.starl.platforms.android.PhoneConfig.class}) {
            urls.add(anchor.getProtectionDomain().getCodeSource().getLocation());
        }
        ClassLoader withoutBeans = new ClassLoader(ClassLoader.getPlatformClassLoader()) {
            @Override
            protected Class<?> loadClass(String name, boolean resolve) throws ClassNotFoundException {
                if (name.startsWith("java.beans.")) {
                    throw new ClassNotFoundException(name + " (not on Android)");
                }
                return super.loadClass(name, resolve);
            }
        };
        try (java.net.URLClassLoader phone = new java.net.URLClassLoader(urls.toArray(new java.net.URL[0]),
                withoutBeans)) {
            Class<?> config = phone.loadClass("org.starl.platforms.android.PhoneConfig");
            assertThat(config.getClassLoader()).isSameAs(phone);
            String json = """
                    {"id": 0, "participants": ["127.0.0.1:7001"], "groupKey": {"passphrase": "lab key"},
                     "bluetooth": "00:06:66:4A:1B:2C", "positions": {"port": 9001, "name": "create0"},
                     "world": {"min": [0, 0, 0], "max": [4000, 3000, 0],
                               "obstacles": [{"type": "polygon", "points": [[0, 0], [500, 0], [0, 500]]}]},
                     "program": "org.starl.apps.WaypointRace"}
                    """;
            Object read = config.getMethod("parse", Path.class, String.class, Path.class, String.class)
                    .invoke(null, Path.of("config"), json, dir, null);
            Object obstacles = config.getMethod("obstacles").invoke(read);
            assertThat(obstacles.toString()).contains("PrismObstacle");
            Class<?> java7 = phone.loadClass("com.fasterxml.jackson.databind.ext.Java7Support");
            assertThat(java7.getMethod("instance").invoke(null)).as("Jackson runs without its java.beans support")
                    .isNull();
        }
    }

    @Test
    void aJarWithoutAProgramIsBadInput() throws IOException {
        Path notAnApp = dir.resolve("empty.jar");
        try (var out = new java.util.jar.JarOutputStream(java.nio.file.Files.newOutputStream(notAnApp))) {
            out.putNextEntry(new JarEntry("x.txt"));
            out.closeEntry();
        }
        StringWriter err = new StringWriter();
        CommandLine commandLine = StarlCommand.newCommandLine();
        commandLine.setErr(new PrintWriter(err, true));
        int code = commandLine.execute("android", notAnApp.toString(), "-o", dir.resolve("x.jar").toString());
        assertThat(code).isEqualTo(StarlCommand.EXIT_BAD_INPUT);
        assertThat(err.toString()).contains("the manifest names no program");
    }

    /** Magic "dex\n0NN\0", the file size and the Adler-32 checksum of the header agree with the bytes. */
    static void assertValidDex(byte[] dex) {
        assertThat(new String(dex, 0, 4, java.nio.charset.StandardCharsets.US_ASCII)).isEqualTo("dex\n");
        assertThat(dex[7]).isZero();
        int version = Integer.parseInt(new String(dex, 4, 3, java.nio.charset.StandardCharsets.US_ASCII));
        assertThat(version).isGreaterThanOrEqualTo(35);
        ByteBuffer header = ByteBuffer.wrap(dex).order(ByteOrder.LITTLE_ENDIAN);
        assertThat(header.getInt(32)).as("file_size").isEqualTo(dex.length);
        Adler32 adler = new Adler32();
        adler.update(dex, 12, dex.length - 12);
        assertThat((int) adler.getValue()).as("checksum").isEqualTo(header.getInt(8));
        assertThat(header.getInt(40)).as("endian tag").isEqualTo(0x12345678);
    }
}
