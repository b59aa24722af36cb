package org.starl.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The {@code starl} command. Each capability adds its subcommand here when it exists;
 * exit codes follow the CLI contract: 0 success, 1 a check failed, 64 usage error,
 * 65 bad input, 70 internal error.
 */
@Command(
        name = "starl",
        mixinStandardHelpOptions = true,
        versionProvider = StarlVersion.class,
        description = "StarL: program teams of mobile robots, simulate them, run them on real robots.",
        subcommands = {CommandLine.HelpCommand.class, CompileCommand.class, SimCommand.class, CheckCommand.class,
            PlotCommand.class, ExportCommand.class, ReplayCommand.class, BenchCommand.class, RunCommand.class, AndroidCommand.class})
public final class StarlCommand implements Runnable {

    /** Exit code for a usage error (bad option or argument). */
    static final int EXIT_USAGE = 64;
    /** Exit code for bad input: a program, scenario or trace that cannot be used. */
    static final int EXIT_BAD_INPUT = 65;
    /** Exit code for an internal error, which is a bug. */
    static final int EXIT_INTERNAL = 70;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** Entry point of the runnable jar. */
    public static void main(String[] args) {
        System.exit(execute(args));
    }

    /** Runs the command line and returns its exit code; never throws. */
    static int execute(String... args) {
        return newCommandLine().execute(args);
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
        commandLine.setExecutionExceptionHandler(new InternalErrorHandler());
        useUsageExitCode(commandLine);
        return commandLine;
    }
}
