package org.starl.cli;

import java.io.BufferedWriter;
import java.io.OutputStreamWriter;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.charset.Charset;
import java.util.Arrays;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.starl.lang.build.InMemoryJavac;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The {@code starl} command. Each capability adds its subcommand here when it exists. Every
 * command exits by one rule (sysexits; docs/reference/cli.md): the constants below, a bad option
 * or argument mapped to {@link #EXIT_USAGE} by picocli, and a {@link CommandException} thrown
 * by a command (a missing input file, an output that cannot be made) mapped to its code by
 * {@link CommandExceptionHandler}, which also makes any other exception {@link #EXIT_INTERNAL}.
 */
@Command(
        name = "starl",
        mixinStandardHelpOptions = true,
        versionProvider = StarlVersion.class,
        description = "StarL: program teams of mobile robots, simulate them, run them on real robots.",
        subcommands = {CommandLine.HelpCommand.class, CompileCommand.class, SimCommand.class, CheckCommand.class,
            PlotCommand.class, ExportCommand.class, ReplayCommand.class, BenchCommand.class, RunCommand.class, FakeCommand.class,
            AndroidCommand.class, SweepCommand.class, FalsifyCommand.class},
        footerHeading = "%nExamples:%n",
        footer = {"  starl sim examples/wall-tour.json --trace out/tour.jsonl",
            "  starl check out/tour.jsonl",
            "  starl help sim",
            "",
            "Every command and option, the exit codes and more examples:",
            "  docs/reference/cli.md"},
        exitCodeListHeading = "%nExit codes (every command):%n",
        exitCodeList = {
            "0:success",
            "1:the command's verdict is negative (check found a violation; sim --fail-on)",
            "64:usage error: a bad or missing option or argument (no command given)",
            "65:bad input data: a program, scenario, config or trace that cannot be used",
            "66:an input file does not exist or cannot be read",
            "70:internal error (a bug of StarL)",
            "73:an output cannot be created",
            "130:interrupted by Ctrl-C (sim prints its whole summary first)"})
public final class StarlCommand implements Callable<Integer> {

    /** Exit code for success. */
    static final int EXIT_OK = 0;
    /** Exit code for a negative verdict: a property violated, a failure asked to fail the command. */
    static final int EXIT_NEGATIVE = 1;
    /** Exit code for a usage error (bad option or argument), sysexits' EX_USAGE. */
    static final int EXIT_USAGE = 64;
    /** Exit code for bad input data: a program, scenario, config or trace that cannot be used (EX_DATAERR). */
    static final int EXIT_BAD_INPUT = 65;
    /** Exit code for an input file that does not exist or cannot be read (EX_NOINPUT). */
    static final int EXIT_NO_INPUT = 66;
    /** Exit code for work that this machine or checkout lacks what it needs to do (EX_UNAVAILABLE). */
    static final int EXIT_UNAVAILABLE = 69;
    /** Exit code for an internal error, which is a bug (EX_SOFTWARE). */
    static final int EXIT_INTERNAL = 70;
    /** Exit code for an output that cannot be created or written (EX_CANTCREAT). */
    static final int EXIT_CANNOT_CREATE = 73;
    /** Exit code after Ctrl-C: 128 + SIGINT, what a shell reports for a process ended by it. */
    static final int EXIT_INTERRUPTED = 130;

    /** The environment variable by which a launcher names the command the user typed. */
    static final String COMMAND_NAME_ENV = "STARL_COMMAND";
    /** {@link #COMMAND_NAME_ENV}'s value from {@code bin/starlc}: the compiler under its own name. */
    static final String STARLC = "starlc";

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    /** {@code starl} alone: the usage on stderr, and a usage error, since no command was given. */
    @Override
    public Integer call() {
        spec.commandLine().getErr().println("starl: no command given");
        spec.commandLine().usage(spec.commandLine().getErr());
        spec.commandLine().getErr().flush();
        return EXIT_USAGE;
    }

    /** Entry point of the runnable jar. */
    public static void main(String[] args) {
        System.exit(execute(System.getenv(COMMAND_NAME_ENV), args));
    }

    /** Runs the command line and returns its exit code; never throws. */
    static int execute(String... args) {
        return newCommandLine().execute(args);
    }

    /**
     * Runs the command line as the command {@code typed} (from {@link #COMMAND_NAME_ENV}, null for
     * {@code starl}): {@code bin/starlc} runs {@code starl compile ARGS}, which is then the compiler
     * under its own name, so that its help and messages say {@code starlc}.
     */
    static int execute(String typed, String... args) {
        if (args.length > 0 && args[0].equals("compile")) {
            // javac starts on another core while the program is read and checked on this one.
            InMemoryJavac.warmUpInBackground();
            boolean starlc = STARLC.equals(typed);
            String[] words = Arrays.copyOfRange(args, 1, args.length);
            Optional<CompileRequest> plain = PlainCompileLine.recognize(Arrays.asList(words));
            if (plain.isPresent()) {
                return compilePlain(plain.get(), starlc ? STARLC : "starl compile",
                        standardWriter(System.out, "sun.stdout.encoding"), standardWriter(System.err, "sun.stderr.encoding"));
            }
            return starlc ? starlcCommandLine().execute(words) : compileCommandLine().execute(args);
        }
        return execute(args);
    }

    /**
     * Runs a plain {@code starl compile} line ({@link PlainCompileLine}) without picocli, as the
     * command {@code name}; prints, writes and exits as picocli's {@link CompileCommand} does.
     */
    static int compilePlain(CompileRequest request, String name, PrintWriter out, PrintWriter err) {
        try {
            return new CompileCommand().compile(request, name, out, err);
        } catch (Exception e) {
            return CommandExceptionHandler.report(e, name, err);
        } finally {
            out.flush();
            err.flush();
        }
    }

    /**
     * A writer on {@code stream} as picocli makes one for its command lines, so that a command run
     * without picocli writes the same bytes: in the encoding the JDK found for the terminal
     * (the property {@code encodingProperty}), else the default one.
     */
    private static PrintWriter standardWriter(PrintStream stream, String encodingProperty) {
        String encoding = System.getProperty(encodingProperty);
        Charset charset = Charset.defaultCharset();
        if (encoding != null) {
            try {
                charset = Charset.forName(encoding.equalsIgnoreCase("cp65001") ? "UTF-8" : encoding);
            } catch (IllegalArgumentException unknown) {
                // As picocli: an encoding this JVM does not know leaves the default one.
            }
        }
        return new PrintWriter(new BufferedWriter(new OutputStreamWriter(stream, charset)), true);
    }

    /** A bad option or argument exits with 64 at every level, not picocli's default 2. */
    private static void useUsageExitCode(CommandLine commandLine) {
        commandLine.getCommandSpec().exitCodeOnInvalidInput(EXIT_USAGE);
        for (CommandLine subcommand : commandLine.getSubcommands().values()) {
            useUsageExitCode(subcommand);
        }
    }

    static CommandLine newCommandLine() {
        CommandLine commandLine = new CommandLine(new StarlCommand());
        commandLine.setExecutionExceptionHandler(new CommandExceptionHandler());
        useUsageExitCode(commandLine);
        return commandLine;
    }

    /**
     * {@code starl compile ...}: the command line of {@code starl} with its compile command alone,
     * which parses, prints and exits as {@link #newCommandLine()} does for arguments that start
     * with {@code compile}. The other commands are not built: picocli would read every option of
     * every one of them and load their classes, some 0.2 s of CPU time (docs/reference/cli.md, "Start-up").
     */
    static CommandLine compileCommandLine() {
        CommandLine commandLine = new CommandLine(CommandLine.Model.CommandSpec.create().name("starl"));
        commandLine.addSubcommand("compile", new CompileCommand());
        commandLine.setExecutionExceptionHandler(new CommandExceptionHandler());
        useUsageExitCode(commandLine);
        return commandLine;
    }

    /** {@code starlc}: the compile command on its own, named {@code starlc}. */
    static CommandLine starlcCommandLine() {
        CommandLine commandLine = new CommandLine(new CompileCommand());
        commandLine.setCommandName(STARLC);
        // Its examples say what the user types: starlc, not starl compile.
        CommandLine.Model.UsageMessageSpec usage = commandLine.getCommandSpec().usageMessage();
        usage.footer(Arrays.stream(usage.footer()).map(line -> line.replace("starl compile", STARLC))
                .toArray(String[]::new));
        commandLine.setExecutionExceptionHandler(new CommandExceptionHandler());
        useUsageExitCode(commandLine);
        return commandLine;
    }
}
