package org.starl.cli;

import com.android.tools.r8.CompilationFailedException;
import com.android.tools.r8.D8;
import com.android.tools.r8.D8Command;
import com.android.tools.r8.Diagnostic;
import com.android.tools.r8.DiagnosticsHandler;
import com.android.tools.r8.OutputMode;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.jar.Attributes;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import java.util.jar.JarOutputStream;
import java.util.jar.Manifest;
import java.util.stream.Stream;
import org.starl.platforms.android.StarlAndroid;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.RobotRuntime;
import org.starl.runtime.program.StarlProgram;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code starl android APP.jar -o APP-android.jar}: dexes the app, the runtime, the Create
 * platform and the Android launcher with D8 for API level 26. The result holds
 * {@code classes.dex} and a manifest naming the program. Exit codes: 0 written, 64 usage
 * error, 65 the app jar cannot be used, 70 D8 failed (a bug).
 */
@Command(name = "android", mixinStandardHelpOptions = true,
        description = {"Make the jar that runs a program on an Android phone driving an iRobot Create "
            + "(classes.dex, API level 26; docs/deployment.md).",
            "Exit codes: 0 written, 64 usage error, 65 the app cannot be used, 70 D8 failed."})
final class AndroidCommand implements Callable<Integer> {
    static final int MIN_API = 26;

    @Parameters(paramLabel = "APP.jar", description = "the program, a jar made by starl compile")
    private Path app;

    @Option(names = "-o", required = true, paramLabel = "APP-android.jar", description = "the jar to write")
    private Path output;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        String program;
        try (JarFile jar = new JarFile(app.toFile())) {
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
        DexBundle bundle = new DexBundle();
        bundle.addJar(app);
        bundle.addPackageOf(RobotRuntime.class);
        bundle.addPackageOf(IRobotCreate.class);
        bundle.addPackageOf(StarlAndroid.class);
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
            writeResult(dex, program);
            out.println("wrote " + output + ": " + bundle.size() + " classes as dex for API level " + MIN_API
                    + "; program " + program);
            out.println("on the phone: dalvikvm -cp " + output.getFileName() + " " + StarlAndroid.class.getName()
                    + " ROBOT.properties");
            return 0;
        } finally {
            deleteTree(work);
        }
    }

    private void writeResult(Path dex, String program) throws IOException {
        Manifest manifest = new Manifest();
        manifest.getMainAttributes().put(Attributes.Name.MANIFEST_VERSION, "1.0");
        manifest.getMainAttributes().putValue(StarlProgram.MANIFEST_ATTRIBUTE, program);
        manifest.getMainAttributes().putValue("Main-Class", StarlAndroid.class.getName());
        Path parent = output.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        try (OutputStream file = Files.newOutputStream(output); JarOutputStream jar = new JarOutputStream(file, manifest);
             Stream<Path> files = Files.list(dex)) {
            for (Path part : (Iterable<Path>) files.sorted()::iterator) {
                jar.putNextEntry(new JarEntry(part.getFileName().toString()));
                Files.copy(part, jar);
                jar.closeEntry();
            }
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
