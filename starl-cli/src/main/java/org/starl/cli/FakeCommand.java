package org.starl.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * {@code starl fake create --pty} and {@code starl fake ardrone2}: a robot that is not there, for
 * {@code starl run} to drive, to rehearse a deployment without hardware (docs/deployment.md).
 */
@Command(name = "fake", mixinStandardHelpOptions = true,
        subcommands = {FakeCreateCommand.class, FakeDroneCommand.class},
        description = {"Play a robot that is not there, for starl run to drive: a Create on a pseudo-terminal, "
            + "an AR.Drone 2.0 on this machine's UDP ports (docs/deployment.md). Runs until Ctrl-C."},
        footerHeading = "%nExamples:%n",
        footer = {"  starl fake create --pty --start 500,500,0 --feed 9001",
            "  starl fake ardrone2 --address 127.0.0.2 --feed 9001 --name drone0"},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"64:no robot named (create or ardrone2)"})
final class FakeCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        spec.commandLine().getErr().println("starl fake: name the robot to play: starl fake create --pty, "
                + "or starl fake ardrone2");
        return StarlCommand.EXIT_USAGE;
    }
}
