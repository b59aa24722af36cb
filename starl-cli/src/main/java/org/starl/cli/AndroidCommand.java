package org.starl.cli;

import com.android.tools.r8.CompilationFailedException;
import com.android.tools.r8.D8;
import com.android.tools.r8.D8Command;
import com.android.tools.r8.Diagnostic;
import com.android.tools.r8.DiagnosticsHandler;
import com.android.tools.r8.OutputMode;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.GeneralSecurityException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.jar.Attributes;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import java.util.jar.JarOutputStream;
import java.util.jar.Manifest;
import java.util.stream.Stream;
import org.starl.cli.apk.Apk;
import org.starl.cli.apk.AppManifest;
import org.starl.cli.apk.SigningKey;
import org.starl.json.StrictJson;
import org.starl.platforms.android.StarlAndroid;
import org.starl.platforms.android.app.AppComponents;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.RobotRuntime;
import org.starl.runtime.program.StarlProgram;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code starl android APP.jar -o APP.apk}: dexes the app, the runtime, the Create platform,
 * the JSON toolkit and the phone app with D8 for API level 26 and makes a signed APK of them (or, with
 * {@code -o APP-android.jar}, a jar of {@code classes.dex} for {@code dalvikvm}). Exit codes: 0
 * written, 64 usage error, 65 the app jar or the key cannot be used, 66 the app jar, the keystore
 * or a password file does not exist, 70 D8 failed (a bug), 73 the output cannot be written.
 */
@Command(name = "android", mixinStandardHelpOptions = true,
        description = {"Make the APK that runs a program on an Android phone driving an iRobot Create "
            + "(API level 26 and later; docs/deployment.md). With -o NAME.jar: a jar of classes.dex instead.",
            "Signed with --keystore/--key-alias, or with a debug key made on first use and kept. The keystore's "
            + "password comes from --ks-pass (env:NAME or file:PATH), else from the environment variable "
            + AndroidCommand.STORE_PASSWORD_ENV + ", else it is asked for on the terminal."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl compile apps/waypoint-race/waypoint-race.starl -o race.jar",
            "  starl android race.jar -o race.apk && adb install -r race.apk",
            "  starl android race.jar -o race.apk --keystore k.p12 --key-alias me"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:written",
            "64:usage error: a bad option, no password to be had",
            "65:the app jar or the key cannot be used",
            "66:the app jar, the keystore or a password file does not exist or cannot be read",
            "70:D8 failed (a bug)",
            "73:the APK or jar cannot be written"})
final class AndroidCommand implements Callable<Integer> {
    static final int MIN_API = AppManifest.MIN_SDK;
    static final String STORE_PASSWORD_ENV = "STARL_KEYSTORE_PASSWORD";

    @Parameters(paramLabel = "APP.jar", description = "the program, a jar made by starl compile")
    private Path app;

    @Option(names = "-o", required = true, paramLabel = "APP.apk",
            description = "the APK to write (a name ending in .jar writes the dex jar instead)")
    private Path output;

    @Option(names = "--keystore", paramLabel = "FILE", description = "the keystore (PKCS#12 or JKS) with the signing key")
    private Path keystore;

    @Option(names = "--key-alias", paramLabel = "ALIAS", description = "the signing key's alias in --keystore")
    private String keyAlias;

    @Option(names = "--ks-pass", paramLabel = "env:NAME|file:PATH",
            description = "where the keystore's password is: an environment variable or the first line of a file")
    private String storePasswordSource;

    @Option(names = "--key-pass", paramLabel = "env:NAME|file:PATH",
            description = "where the key's password is, if it differs from the keystore's")
    private String keyPasswordSource;

    @Option(names = "--debug-keystore", paramLabel = "FILE",
            description = "where the debug key is kept when no --keystore is given (default: ~/.starl/debug.keystore)")
    private Path debugKeystore;

    @Option(names = "--package", paramLabel = "NAME",
            description = "the application id (default: from the program's class, e.g. org.starl.apps.waypointrace)")
    private String packageName;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        String program;
        try (JarFile jar = new JarFile(MissingInputFile.check(app).toFile())) {
            Manifest manifest = jar.getManifest();
            program = manifest == null ? null : manifest.getMainAttributes().getValue(StarlProgram.MANIFEST_ATTRIBUTE);
        } catch (IOException e) {
            err.println(app + ": not a jar file (" + e.getMessage() + ")");
            return StarlCommand.EXIT_BAD_INPUT;
        }
        if (program == null) {
            err.println(app + ": the manifest names no program (attribute " + StarlProgram.MANIFEST_ATTRIBUTE
                    + "); make the jar with starl compile");
            return StarlCommand.EXIT_BAD_INPUT;
        }
        boolean apk = !output.getFileName().toString().endsWith(".jar");
        if (apk && !output.getFileName().toString().endsWith(".apk")) {
            err.println("starl android: -o " + output + ": the name must end in .apk (or .jar for the dex jar)");
            return StarlCommand.EXIT_USAGE;
        }
        String application = packageName != null ? packageName : AppManifest.packageFor(program);
        String problem = AppManifest.packageProblem(application);
        if (problem != null) {
            err.println("starl android: --package " + application + ": " + problem);
            return StarlCommand.EXIT_USAGE;
        }
        if ((keystore == null) != (keyAlias == null)) {
            err.println("starl android: give --keystore and --key-alias together");
            return StarlCommand.EXIT_USAGE;
        }
        SigningKey key = null;
        if (apk) {
            try {
                key = signingKey(err);
            } catch (SigningKey.KeyException e) {
                err.println("starl android: " + e.getMessage());
                return StarlCommand.EXIT_BAD_INPUT;
            } catch (MissingPassword e) {
                err.println("starl android: " + e.getMessage());
                return StarlCommand.EXIT_USAGE;
            }
        }
        DexBundle bundle = bundle(app);
        Path work = Files.createTempDirectory("starl-android");
        try {
            Path input = work.resolve("classes.jar");
            bundle.writeJar(input);
            Path dex = Files.createDirectories(work.resolve("dex"));
            List<String> problems = new ArrayList<>();
            try {
                D8.run(D8Command.builder(new Collect(problems))
                        .addProgramFiles(input)
                        .addLibraryFiles(Path.of(System.getProperty("java.home")))
                        .setMinApiLevel(MIN_API)
                        .setOutput(dex, OutputMode.DexIndexed)
                        .build());
            } catch (CompilationFailedException e) {
                err.println("starl android: D8 failed: " + String.join("; ", problems));
                return StarlCommand.EXIT_INTERNAL;
            }
            if (!apk) {
                writeResult(dex, program);
                out.println("wrote " + output + ": " + bundle.size() + " classes as dex for API level " + MIN_API
                        + "; program " + program);
                out.println("on the phone: dalvikvm -cp " + output.getFileName() + " " + StarlAndroid.class.getName()
                        + " ROBOT.json");
                return 0;
            }
            AppManifest manifest = new AppManifest(application, label(program), 1, version(), program,
                    AppComponents.ACTIVITY, AppComponents.SERVICE, AppComponents.PROVIDER,
                    AppComponents.traceAuthority(application));
            byte[] signed;
            try {
                signed = Apk.build(manifest, Files.readAllBytes(dex.resolve("classes.dex")), key);
            } catch (GeneralSecurityException e) {
                err.println("starl android: cannot sign with the key: " + e.getMessage());
                return StarlCommand.EXIT_BAD_INPUT;
            }
            try {
                Files.write(CannotCreateOutput.parentsOf(output), signed);
            } catch (IOException e) {
                throw CannotCreateOutput.writing(output, e);
            }
            out.println("wrote " + output + ": " + application + ", " + bundle.size() + " classes, API level "
                    + MIN_API + " to " + AppManifest.TARGET_SDK + ", signed by " + key.certificate().getSubjectX500Principal()
                    .getName() + "; program " + program);
            out.println("install: adb install -r " + output.getFileName());
            return 0;
        } finally {
            deleteTree(work);
        }
    }

    /**
     * Everything the phone runs: the app's classes, the runtime, the Create platform, the Android
     * platform and app, and the JSON toolkit the phone reads its config with (starl-json and
     * Jackson's core, databind and annotations; the phone reads trees only).
     */
    static DexBundle bundle(Path app) throws IOException {
        DexBundle bundle = new DexBundle();
        bundle.addJar(app);
        bundle.addPackageOf(RobotRuntime.class);
        bundle.addPackageOf(IRobotCreate.class);
        bundle.addPackageOf(StarlAndroid.class);
        bundle.addPackageOf(StrictJson.class);
        bundle.addPackageOf(JsonFactory.class);
        bundle.addPackageOf(ObjectMapper.class);
        bundle.addPackageOf(JsonProperty.class);
        return bundle;
    }

    private SigningKey signingKey(PrintWriter err) throws SigningKey.KeyException, MissingPassword, IOException {
        if (keystore == null) {
            Path file = debugKeystore != null ? debugKeystore
                    : Path.of(System.getProperty("user.home"), ".starl", "debug.keystore");
            boolean made = !Files.exists(file);
            SigningKey key = SigningKey.debugKey(file);
            if (made) {
                err.println("starl android: made a debug key in " + file + " (keep it: a phone takes an update only "
                        + "from the same key)");
            }
            return key;
        }
        MissingInputFile.check(keystore, "--keystore");
        char[] store = storePasswordSource != null ? password("--ks-pass", storePasswordSource)
                : prompt("password of keystore " + keystore + ": ");
        char[] key = keyPasswordSource != null ? password("--key-pass", keyPasswordSource) : store;
        return SigningKey.load(keystore, keyAlias, store, key);
    }

    /** The password {@code source} points to: {@code env:NAME} or {@code file:PATH} (its first line). */
    private static char[] password(String option, String source) throws MissingPassword, IOException {
        if (source.startsWith("env:")) {
            String value = System.getenv(source.substring(4));
            if (value == null) {
                throw new MissingPassword(option + " " + source + ": the environment variable is not set");
            }
            return value.toCharArray();
        }
        if (source.startsWith("file:")) {
            Path file = MissingInputFile.check(Path.of(source.substring(5)), option);
            List<String> lines = Files.readAllLines(file);
            return (lines.isEmpty() ? "" : lines.get(0)).toCharArray();
        }
        throw new MissingPassword(option + " " + source + ": expected env:NAME or file:PATH");
    }

    /** The keystore's password from the environment, else typed on the terminal. */
    private static char[] prompt(String prompt) throws MissingPassword {
        String value = System.getenv(STORE_PASSWORD_ENV);
        if (value != null) {
            return value.toCharArray();
        }
        java.io.Console console = System.console();
        if (console == null) {
            throw new MissingPassword("no password for the keystore: give --ks-pass, set " + STORE_PASSWORD_ENV
                    + " or run on a terminal to be asked");
        }
        char[] typed = console.readPassword("%s", prompt);
        if (typed == null) {
            throw new MissingPassword("no password given");
        }
        return typed;
    }

    /** The name under the icon: the program's class name, {@code WaypointRace}. */
    private static String label(String program) {
        return program.substring(program.lastIndexOf('.') + 1);
    }

    private static String version() {
        String[] lines = new StarlVersion().getVersion();
        return lines[0].substring(lines[0].indexOf(' ') + 1);
    }

    /** No password could be had: a usage error. */
    private static final class MissingPassword extends Exception {
        private static final long serialVersionUID = 1L;

        MissingPassword(String message) {
            super(message);
        }
    }

    private void writeResult(Path dex, String program) throws IOException {
        Manifest manifest = new Manifest();
        manifest.getMainAttributes().put(Attributes.Name.MANIFEST_VERSION, "1.0");
        manifest.getMainAttributes().putValue(StarlProgram.MANIFEST_ATTRIBUTE, program);
        manifest.getMainAttributes().putValue("Main-Class", StarlAndroid.class.getName());
        try (OutputStream file = Files.newOutputStream(CannotCreateOutput.parentsOf(output));
             JarOutputStream jar = new JarOutputStream(file, manifest); Stream<Path> files = Files.list(dex)) {
            for (Path part : (Iterable<Path>) files.sorted()::iterator) {
                jar.putNextEntry(new JarEntry(part.getFileName().toString()));
                Files.copy(part, jar);
                jar.closeEntry();
            }
        } catch (java.nio.file.FileSystemException e) {
            throw CannotCreateOutput.writing(output, e);
        }
    }

    private static void deleteTree(Path root) throws IOException {
        try (Stream<Path> files = Files.walk(root)) {
            for (Path file : (Iterable<Path>) files.sorted((a, b) -> b.compareTo(a))::iterator) {
                Files.deleteIfExists(file);
            }
        }
    }

    /** Keeps D8's errors for the message; warnings about the JDK library are not the user's concern. */
    private static final class Collect implements DiagnosticsHandler {
        private final List<String> problems;

        Collect(List<String> problems) {
            this.problems = problems;
        }

        @Override
        public void error(Diagnostic diagnostic) {
            problems.add(diagnostic.getDiagnosticMessage());
        }

        @Override
        public void warning(Diagnostic diagnostic) {
        }

        @Override
        public void info(Diagnostic diagnostic) {
        }
    }
}
