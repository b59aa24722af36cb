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
                    .contains("Lorg/starl/platforms/android/StarlAndroid;");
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
        assertThat(bundle.size()).isGreaterThan(100);
        assertThat(own).contains("org/starl/platforms/android/app/StarlActivity",
                "org/starl/platforms/android/app/RobotService", "org/starl/platforms/android/app/NewerApi");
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
