package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/**
 * One exit-code rule for every command (docs/reference/cli.md): a missing input file is 66 and a
 * message naming it, whatever the command; an output whose directory is missing is made, one that
 * cannot be made is 73; no command is 64; every command's help has examples and its exit codes.
 */
class ExitCodeRuleTest {
    @TempDir
    Path dir;

    @Test
    void aMissingInputFileIs66NamingItForEveryCommandThatReadsOne() throws Exception {
        String missing = dir.resolve("nothere").toString();
        Path robot = Files.writeString(dir.resolve("robot.json"), "{}");
        List<String[]> commands = List.of(
                new String[] {"compile", missing + ".starl"},
                new String[] {"sim", missing + ".json"},
                new String[] {"check", missing + ".jsonl"},
                new String[] {"plot", missing + ".jsonl", "-o", dir.resolve("plots").toString()},
                new String[] {"replay", missing + ".jsonl", "--screenshot", dir.resolve("s.png").toString()},
                new String[] {"export", missing + ".jsonl", "-o", dir.resolve("tables").toString()},
                new String[] {"android", missing + ".jar", "-o", dir.resolve("x.apk").toString()},
                new String[] {"run", missing + ".jar", "--robot", robot.toString()});
        for (String[] command : commands) {
            CliRun run = CliRun.of(command);
            assertThat(run.exitCode()).as(String.join(" ", command) + ": " + run.err()).isEqualTo(66);
            assertThat(run.err()).as(command[0]).isEqualTo("starl " + command[0] + ": " + command[1] + ": no such file\n");
        }
        assertThat(dir.resolve("plots")).as("nothing is made for a command that cannot start").doesNotExist();
    }

    @Test
    void androidOfAMissingJarSaysNoSuchFileNotThatItIsNoJar() {
        String missing = dir.resolve("nothere.jar").toString();
        CliRun run = CliRun.of("android", missing, "-o", dir.resolve("x.apk").toString());
        assertThat(run.exitCode()).isEqualTo(66);
        assertThat(run.err()).isEqualTo("starl android: " + missing + ": no such file\n").doesNotContain("not a jar");
    }

    @Test
    void aMissingRobotConfigAndADirectoryGivenAsInputAre66Too() throws Exception {
        String config = dir.resolve("robot.json").toString();
        Path app = Files.writeString(dir.resolve("app.starl"), "x: Int = 0\n");
        CliRun run = CliRun.of("run", app.toString(), "--robot", config);
        assertThat(run.exitCode()).isEqualTo(66);
        assertThat(run.err()).isEqualTo("starl run: --robot " + config + ": no such file\n");
        CliRun directory = CliRun.of("check", dir.toString());
        assertThat(directory.exitCode()).isEqualTo(66);
        assertThat(directory.err()).isEqualTo("starl check: " + dir + ": a directory, not a file\n");
    }

    @Test
    void simMakesTheMissingDirectoriesOfItsTraceAsCompileDoesOfItsJarAndBothRefuseAFileInTheWay() throws Exception {
        Path scenario = Files.writeString(dir.resolve("s.json"), """
                {"app": "%s", "until": 1, "robots": [{"platform": "irobot-create", "start": [1000, 1000]}]}"""
                .formatted(Path.of("..", "apps", "patrol", "patrol.starl").toAbsolutePath().normalize()));
        Path trace = dir.resolve("no/such/dir/t.jsonl");
        CliRun sim = CliRun.of("sim", scenario.toString(), "--trace", trace.toString());
        assertThat(sim.exitCode()).as(sim.err()).isZero();
        assertThat(trace).isRegularFile();

        Path file = Files.writeString(dir.resolve("a-file"), "");
        CliRun blocked = CliRun.of("sim", scenario.toString(), "--trace", file.resolve("t.jsonl").toString());
        assertThat(blocked.exitCode()).isEqualTo(73);
        assertThat(blocked.err()).isEqualTo("starl sim: cannot create " + file.resolve("t.jsonl") + ": " + file
                + " is a file, not a directory\n");
        CliRun plots = CliRun.of("plot", trace.toString(), "-o", file.resolve("plots").toString());
        assertThat(plots.exitCode()).isEqualTo(73);
        assertThat(plots.err()).startsWith("starl plot: cannot create " + file.resolve("plots") + ": ");
    }

    @Test
    void starlAloneShowsItsUsageOnStderrAndIsAUsageError() {
        CliRun run = CliRun.of();
        assertThat(run.exitCode()).isEqualTo(64);
        assertThat(run.out()).isEmpty();
        assertThat(run.err()).startsWith("starl: no command given\nUsage: starl [-hV] [COMMAND]").contains("Commands:")
                .contains("Exit codes (every command):");
    }

    @Test
    void aBadValueOfAnOptionIsAUsageErrorNamingTheOption() {
        CliRun run = CliRun.of("sim", "s.json", "--fail-on", "warnings");
        assertThat(run.exitCode()).isEqualTo(64);
        assertThat(run.err()).contains("--fail-on").contains("warnings").contains("errors, violations");
    }

    @Test
    void everyCommandsHelpHasAnExampleAndItsExitCodes() {
        List<String> without = new ArrayList<>();
        for (CommandLine command : StarlCommand.newCommandLine().getSubcommands().values()) {
            if (command.getCommandName().equals("help")) {
                continue;
            }
            String help = command.getUsageMessage();
            if (!help.contains("\nExamples:\n  starl " + command.getCommandName() + " ")
                    && !help.contains("\nExamples:\n  starl compile ")) {
                without.add(command.getCommandName() + " has no example");
            }
            if (!help.contains("\nExit codes:\n")) {
                without.add(command.getCommandName() + " has no exit codes");
            }
            for (String code : command.getCommandSpec().usageMessage().exitCodeList().keySet()) {
                if (!List.of("0", "1", "64", "65", "66", "69", "70", "73", "130").contains(code.strip())) {
                    without.add(command.getCommandName() + " names exit code " + code + ", outside the rule");
                }
            }
        }
        assertThat(without).isEmpty();
    }
}
