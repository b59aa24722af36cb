package org.starl.cli;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.starl.runtime.program.ProgramFactory;
import org.starl.sim.apps.AppException;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.runtime.trace.TraceWriter;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code starl run APP.jar --robot ROBOT.json}: runs a program on one real robot until Ctrl-C
 * (or SIGTERM) or a fatal error, then stops the robot (Create: drive 0, passive; drone: land) and ends
 * the trace. Exit codes: 64 usage error, 65 bad config or program, 66 the program or the config
 * does not exist, 70 a fatal error while running (device or feed lost) or a bug, 73 the trace
 * cannot be created; stopped by a signal, the process ends as the JVM does on that signal (130
 * for Ctrl-C, 143 for SIGTERM), after the robot is stopped.
 */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = {"Run a program on a real robot: UDP shared memory, position feed, hardware driver "
            + "(docs/deployment.md). Runs until Ctrl-C."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl run race.jar --robot robot0.json",
            "  starl run apps/waypoint-race/waypoint-race.starl --robot drone1.json"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"64:usage error: a bad option",
            "65:a bad robot config or program (the message names the file and field)",
            "66:the program or the robot config does not exist or cannot be read",
            "70:a fatal error while running (the device or the position feed lost), or a bug",
            "73:the trace cannot be created",
            "130:stopped by Ctrl-C, once the robot is stopped (143 for SIGTERM)"})
final class RunCommand implements Callable<Integer> {
    private static final long HOOK_WAIT_S = 15;
    private static final long MAX_STATUS_EVERY_S = 86_400;

    @Parameters(paramLabel = "APP.jar", description = "the program: a jar made by starl compile, or a .starl source")
    private Path app;

    @Option(names = "--robot", required = true, paramLabel = "ROBOT.json", description = "the robot config")
    private Path robotFile;

    @Option(names = "--status-every", paramLabel = "SECONDS", defaultValue = "5",
            description = "seconds between status lines on standard error (fix age, peers heard, what was "
                + "rejected); 0 for none (default: ${DEFAULT-VALUE})")
    private double statusEveryS;

    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws IOException, InterruptedException {
        PrintWriter err = spec.commandLine().getErr();
        if (!(statusEveryS >= 0 && statusEveryS <= MAX_STATUS_EVERY_S)) {
            err.println("starl run: --status-every: expected seconds in 0.." + MAX_STATUS_EVERY_S + ", was " + statusEveryS);
            return StarlCommand.EXIT_USAGE;
        }
        MissingInputFile.check(app);
        MissingInputFile.check(robotFile, "--robot");
        RobotConfig config;
        ProgramFactory program;
        try {
            config = new RobotConfigLoader().load(robotFile);
            program = new AppLoader(new StarlSources()).load(app);
        } catch (RobotConfigException | AppException e) {
            err.println(e.getMessage());
            return StarlCommand.EXIT_BAD_INPUT;
        }
        TraceWriter trace;
        try {
            trace = config.trace() == null ? null : new TraceWriter(newWriter(config.trace()));
        } catch (IOException e) {
            throw CannotCreateOutput.writing(config.trace(), e);
        }
        CountDownLatch end = new CountDownLatch(1);
        CountDownLatch finished = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            end.countDown();
            try {
                finished.await(HOOK_WAIT_S, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "starl-run-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        RealRobot robot = new RealRobot(config, trace, err, end, Math.round(statusEveryS * 1e6));
        try {
            try {
                robot.open(program);
            } catch (IOException | RuntimeException e) {
                err.println(robotFile + ": robot " + config.id() + " cannot start: " + e.getMessage());
                robot.stop("interrupted");
                return StarlCommand.EXIT_INTERNAL;
            }
            err.println("starl run: robot " + config.id() + " (" + config.platform().name() + " on "
                    + config.link().where() + ") is up; waiting for position fixes of '" + config.feedName()
                    + "' on UDP port " + config.feed().getPort() + "; Ctrl-C stops it");
            err.flush();
            end.await();
            String reason = robot.fatalReason();
            err.println("starl run: robot " + config.id() + ": stopping" + (reason == null ? "" : " (" + reason + ")"));
            err.flush();
            robot.stop("interrupted");
            err.println("starl run: robot " + config.id() + ": stopped");
            err.flush();
            return reason == null ? 0 : StarlCommand.EXIT_INTERNAL;
        } finally {
            if (trace != null) {
                trace.close();
            }
            finished.countDown();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // The hook is running: the JVM exits after the signal once this method returns.
            }
        }
    }

    private static BufferedWriter newWriter(Path file) throws IOException {
        return Files.newBufferedWriter(CannotCreateOutput.parentsOf(file), StandardCharsets.UTF_8);
    }
}
