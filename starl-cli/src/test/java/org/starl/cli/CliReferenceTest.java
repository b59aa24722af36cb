package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.OptionSpec;
import picocli.CommandLine.Model.PositionalParamSpec;

/**
 * docs/reference/cli.md against the commands' own picocli model: a section for every command,
 * in it every option and argument and every exit code the command's help lists, and no option
 * named anywhere on the page that no command has, so the page cannot drift from the code.
 */
class CliReferenceTest {
    private static final Path PAGE = Path.of("..", "docs", "reference", "cli.md").toAbsolutePath().normalize();
    private static final Pattern SECTION = Pattern.compile("(?m)^## `starl ([a-z]+)`$");
    private static final Pattern OPTION = Pattern.compile("(?<![\\w-])--[a-z][a-z-]*");
    private static final Map<String, String> SECTIONS = new LinkedHashMap<>();
    private static String page;

    @BeforeAll
    static void read() throws IOException {
        page = Files.readString(PAGE);
        Matcher heading = SECTION.matcher(page);
        List<int[]> starts = new ArrayList<>();
        List<String> names = new ArrayList<>();
        while (heading.find()) {
            starts.add(new int[] {heading.start()});
            names.add(heading.group(1));
        }
        for (int i = 0; i < names.size(); i++) {
            int end = i + 1 < starts.size() ? starts.get(i + 1)[0] : page.length();
            SECTIONS.put(names.get(i), page.substring(starts.get(i)[0], end));
        }
    }

    private static Map<String, CommandSpec> commands() {
        Map<String, CommandSpec> commands = new LinkedHashMap<>();
        for (Map.Entry<String, CommandLine> sub : StarlCommand.newCommandLine().getSubcommands().entrySet()) {
            commands.put(sub.getKey(), sub.getValue().getCommandSpec());
        }
        return commands;
    }

    /** A command and its subcommands ({@code starl sweep report}, {@code starl sweep query}): one section holds them all. */
    private static List<CommandSpec> withSubcommands(CommandSpec command) {
        List<CommandSpec> specs = new ArrayList<>();
        specs.add(command);
        for (CommandLine sub : command.subcommands().values()) {
            specs.addAll(withSubcommands(sub.getCommandSpec()));
        }
        return specs;
    }

    @Test
    void everyCommandHasASectionAndEverySectionIsACommand() {
        assertThat(SECTIONS.keySet()).containsExactlyInAnyOrderElementsOf(commands().keySet());
    }

    @Test
    void everyOptionAndArgumentOfEveryCommandIsInItsSection() {
        List<String> missing = new ArrayList<>();
        for (Map.Entry<String, CommandSpec> command : commands().entrySet()) {
            String section = SECTIONS.getOrDefault(command.getKey(), "");
            for (CommandSpec spec : withSubcommands(command.getValue())) {
                for (OptionSpec option : spec.options()) {
                    if (option.usageHelp() || option.versionHelp()) {
                        continue;
                    }
                    for (String name : option.names()) {
                        if (!section.contains("`" + name + " ") && !section.contains("`" + name + "`")
                                && !section.contains(", `" + name)) {
                            missing.add("starl " + command.getKey() + " " + name);
                        }
                    }
                }
                for (PositionalParamSpec positional : spec.positionalParameters()) {
                    String label = positional.paramLabel().replaceAll("^\\[|\\]$", "");
                    if (!section.contains("| `" + label + "` |")) {
                        missing.add("starl " + command.getKey() + " " + label);
                    }
                }
            }
        }
        assertThat(missing).as("options and arguments missing from " + PAGE).isEmpty();
    }

    @Test
    void everyExitCodeACommandsHelpListsIsInItsSectionsTable() {
        List<String> missing = new ArrayList<>();
        for (Map.Entry<String, CommandSpec> command : commands().entrySet()) {
            String section = SECTIONS.getOrDefault(command.getKey(), "");
            for (CommandSpec spec : withSubcommands(command.getValue())) {
                for (String code : spec.usageMessage().exitCodeList().keySet()) {
                    if (!section.contains("\n| " + code.strip() + " |")) {
                        missing.add(spec.qualifiedName() + ": exit code " + code.strip());
                    }
                }
            }
        }
        assertThat(missing).isEmpty();
        for (String code : StarlCommand.newCommandLine().getCommandSpec().usageMessage().exitCodeList().keySet()) {
            assertThat(page).as("the rule's table").contains("\n| " + code.strip() + " |");
        }
    }

    @Test
    void noOptionOnThePageIsOneNoCommandHas() {
        Set<String> known = new TreeSet<>();
        for (CommandSpec command : commands().values()) {
            for (CommandSpec spec : withSubcommands(command)) {
                for (OptionSpec option : spec.options()) {
                    known.addAll(List.of(option.names()));
                }
            }
        }
        Set<String> unknown = new TreeSet<>();
        Matcher option = OPTION.matcher(page);
        while (option.find()) {
            if (!known.contains(option.group())) {
                unknown.add(option.group());
            }
        }
        assertThat(unknown).isEmpty();
    }
}
