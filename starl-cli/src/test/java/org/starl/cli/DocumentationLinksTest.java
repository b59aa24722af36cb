package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/**
 * The project is self-contained: every link of the README and the docs leads to a file (and a
 * heading) in the repository, and no doc, help text or source comment names a document that
 * is not in it.
 */
class DocumentationLinksTest {
    private static final Path ROOT = Path.of("..").toAbsolutePath().normalize();
    private static final Pattern LINK = Pattern.compile("\\]\\(([^)\\s]+)\\)");
    private static final Pattern DOCUMENT_NAME = Pattern.compile("[\\w./-]*\\b[\\w-]+\\.md\\b");
    /** The specification folder beside the project, spelt in two pieces so this file does not name it. */
    private static final String OUTSIDE = ".." + "/shared";
    /** Markdown files that StarL writes into a user's directory: named as outputs, not as documents to read here. */
    private static final Set<String> WRITTEN = Set.of("report.md");
    private static final Set<String> FILE_NAMES = new HashSet<>();
    private static final List<Path> MARKDOWN = new ArrayList<>();
    private static final List<Path> SOURCES = new ArrayList<>();

    @BeforeAll
    static void listTheRepository() throws IOException {
        try (Stream<Path> files = Files.walk(ROOT)) {
            files.filter(Files::isRegularFile)
                    .filter(p -> !ROOT.relativize(p).toString().matches("(.*/)?(target|\\.git|node_modules)/.*"))
                    .forEach(p -> {
                        FILE_NAMES.add(p.getFileName().toString());
                        String name = p.toString();
                        if (name.endsWith(".md")) {
                            MARKDOWN.add(p);
                        } else if (name.endsWith(".java") || name.endsWith(".starl") || name.endsWith(".json")
                                || name.endsWith(".sh") || p.getParent().getFileName().toString().equals("bin")) {
                            SOURCES.add(p);
                        }
                    });
        }
        assertThat(MARKDOWN).as("the docs were found").hasSizeGreaterThan(5);
    }

    @Test
    void everyLinkOfTheDocsLeadsToAFileAndHeadingOfTheRepository() throws IOException {
        List<String> broken = new ArrayList<>();
        for (Path doc : MARKDOWN) {
            String text = withoutCodeBlocks(Files.readString(doc));
            Matcher link = LINK.matcher(text);
            while (link.find()) {
                String target = link.group(1);
                if (target.matches("[a-z]+:.*")) {
                    continue;
                }
                int hash = target.indexOf('#');
                String file = hash < 0 ? target : target.substring(0, hash);
                Path resolved = file.isEmpty() ? doc : doc.getParent().resolve(file).normalize();
                if (!Files.exists(resolved) || !resolved.startsWith(ROOT)) {
                    broken.add(ROOT.relativize(doc) + ": " + target + " (no such file)");
                } else if (hash >= 0 && resolved.toString().endsWith(".md")
                        && !anchors(resolved).contains(target.substring(hash + 1))) {
                    broken.add(ROOT.relativize(doc) + ": " + target + " (no such heading)");
                }
            }
        }
        assertThat(broken).isEmpty();
    }

    @Test
    void noDocHelpTextOrCommentNamesADocumentThatIsNotInTheRepository() throws IOException {
        List<String> missing = new ArrayList<>();
        for (Path file : MARKDOWN) {
            missing.addAll(missingDocuments(ROOT.relativize(file).toString(), Files.readString(file)));
        }
        for (Path file : SOURCES) {
            // Leniently: the compiler's tests keep a source that is deliberately not UTF-8.
            String text = new String(Files.readAllBytes(file), StandardCharsets.UTF_8);
            missing.addAll(missingDocuments(ROOT.relativize(file).toString(), text));
        }
        CommandLine starl = StarlCommand.newCommandLine();
        missing.addAll(missingDocuments("starl --help", starl.getUsageMessage()));
        for (CommandLine command : starl.getSubcommands().values()) {
            missing.addAll(missingDocuments("starl " + command.getCommandName() + " --help", command.getUsageMessage()));
            for (CommandLine sub : command.getSubcommands().values()) {
                missing.addAll(missingDocuments("starl " + command.getCommandName() + " " + sub.getCommandName()
                        + " --help", sub.getUsageMessage()));
            }
        }
        assertThat(missing).isEmpty();
    }

    private static List<String> missingDocuments(String where, String text) {
        List<String> missing = new ArrayList<>();
        if (text.contains(OUTSIDE)) {
            missing.add(where + ": names " + OUTSIDE + ", outside the repository");
        }
        Matcher name = DOCUMENT_NAME.matcher(text);
        while (name.find()) {
            String mention = name.group();
            String base = mention.substring(mention.lastIndexOf('/') + 1);
            if (!FILE_NAMES.contains(base) && !WRITTEN.contains(base)) {
                missing.add(where + ": " + mention);
            }
        }
        return missing;
    }

    /** The anchors of a page's headings, as GitHub makes them. */
    private static Set<String> anchors(Path doc) {
        Set<String> anchors = new HashSet<>();
        try {
            for (String line : withoutCodeBlocks(Files.readString(doc)).split("\n")) {
                if (line.startsWith("#")) {
                    String heading = line.replaceFirst("^#+\\s*", "").trim().toLowerCase(Locale.ROOT);
                    anchors.add(heading.replaceAll("[^\\p{L}\\p{N} _-]", "").replace(' ', '-'));
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return anchors;
    }

    private static String withoutCodeBlocks(String markdown) {
        return markdown.replaceAll("(?s)```.*?```", "");
    }
}
