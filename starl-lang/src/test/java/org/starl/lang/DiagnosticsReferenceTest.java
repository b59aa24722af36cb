package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.io.TempDir;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.SourceFile;

/**
 * docs/reference/diagnostics.md cannot drift from the compiler: its table lists every code of
 * the catalogue as the compiler has it; every code has a section; the example of each section
 * (its first {@code starl} block) gets exactly that code from the compiler, and its
 * {@code starl fixed} block, where it has one, compiles without a diagnostic.
 */
class DiagnosticsReferenceTest {
    private static final Path PAGE = Path.of("..", "docs", "reference", "diagnostics.md");
    private static final Pattern SECTION = Pattern.compile("^### ([LSNT]\\d\\d)\\b.*$", Pattern.MULTILINE);
    private static final Pattern BLOCK = Pattern.compile("^```(starl[^\\n]*)\\n(.*?)^```$", Pattern.MULTILINE | Pattern.DOTALL);
    /** {@code «N × text»}: text written N times, a {@code #} in it counting 1, 2, ... */
    private static final Pattern REPEAT = Pattern.compile("«(\\d+) × ([^»]*)»");

    @TempDir
    Path dir;

    /** One section: its code and its example blocks by info string ({@code starl}, {@code starl fixed}, {@code starl latin-1}). */
    record Section(String code, List<String[]> blocks) {
        String[] example() {
            return blocks.stream().filter(b -> !b[0].equals("starl fixed")).findFirst().orElse(null);
        }

        String fixed() {
            return blocks.stream().filter(b -> b[0].equals("starl fixed")).map(b -> b[1]).findFirst().orElse(null);
        }
    }

    private static Map<String, Section> sections() throws IOException {
        String text = Files.readString(PAGE);
        Map<String, Section> sections = new LinkedHashMap<>();
        Matcher heading = SECTION.matcher(text);
        List<Integer> starts = new ArrayList<>();
        List<String> codes = new ArrayList<>();
        while (heading.find()) {
            starts.add(heading.start());
            codes.add(heading.group(1));
        }
        for (int i = 0; i < codes.size(); i++) {
            int end = i + 1 < starts.size() ? starts.get(i + 1) : text.length();
            String body = text.substring(starts.get(i), end);
            List<String[]> blocks = new ArrayList<>();
            Matcher block = BLOCK.matcher(body);
            while (block.find()) {
                blocks.add(new String[] {block.group(1).strip(), block.group(2)});
            }
            assertThat(sections.put(codes.get(i), new Section(codes.get(i), blocks)))
                    .as("%s has one section", codes.get(i)).isNull();
        }
        return sections;
    }

    @Test
    void theTableListsEveryDiagnosticOfTheCatalogue() throws IOException {
        String text = Files.readString(PAGE);
        for (DiagnosticCode code : DiagnosticCode.values()) {
            String row = "| " + code.code() + " | " + code.severity().label() + " | "
                    + code.template().replace("|", "\\|") + " |";
            assertThat(text).as("the row of %s in %s", code, PAGE).contains(row);
        }
    }

    @Test
    void everyCodeHasASectionWithAnExampleAndAFix() throws IOException {
        Map<String, Section> sections = sections();
        Set<String> catalogue = Stream.of(DiagnosticCode.values()).map(DiagnosticCode::code).collect(Collectors.toSet());
        assertThat(sections.keySet()).containsExactlyInAnyOrderElementsOf(catalogue);
        String text = Files.readString(PAGE);
        for (Section section : sections.values()) {
            assertThat(section.example()).as("the example of %s", section.code()).isNotNull();
            int at = text.indexOf("### " + section.code());
            int next = text.indexOf("\n### ", at + 1);
            assertThat(text.substring(at, next < 0 ? text.length() : next)).as("the fix of %s", section.code())
                    .contains("**Fix:**");
        }
    }

    @TestFactory
    Stream<DynamicTest> eachExampleGetsExactlyItsCode() throws IOException {
        return sections().values().stream().map(section -> DynamicTest.dynamicTest(section.code(), () -> {
            String[] example = section.example();
            List<Diagnostic> diagnostics = compile(section.code() + ".starl", expanded(example[1]),
                    example[0].equals("starl latin-1"));
            assertThat(diagnostics).as("the diagnostics of the example of %s", section.code()).isNotEmpty();
            assertThat(diagnostics).as("the example of %s gets only that code", section.code())
                    .allSatisfy(d -> assertThat(d.code().code()).as(d.headline()).isEqualTo(section.code()));
            String fixed = section.fixed();
            if (fixed != null) {
                assertThat(compile(section.code() + "-fixed.starl", expanded(fixed), false))
                        .as("the fixed example of %s compiles without a word", section.code()).isEmpty();
            }
        }));
    }

    @Test
    void theNotationOfLongExamplesExpandsAsThePageSays() {
        assertThat(expanded("«3 × ab»")).isEqualTo("ababab");
        assertThat(expanded("f(«3 × p#: Int, »x)")).isEqualTo("f(p1: Int, p2: Int, p3: Int, x)");
    }

    /** {@code «N × text»} written out. */
    static String expanded(String text) {
        Matcher matcher = REPEAT.matcher(text);
        StringBuilder out = new StringBuilder();
        while (matcher.find()) {
            int times = Integer.parseInt(matcher.group(1));
            StringBuilder repeated = new StringBuilder();
            for (int i = 1; i <= times; i++) {
                repeated.append(matcher.group(2).replace("#", Integer.toString(i)));
            }
            matcher.appendReplacement(out, Matcher.quoteReplacement(repeated.toString()));
        }
        matcher.appendTail(out);
        return out.toString();
    }

    /** What the compiler says of {@code text} saved in a file, as {@code starl compile} reads it. */
    private List<Diagnostic> compile(String name, String text, boolean latin1) throws IOException {
        Path file = dir.resolve(name);
        Files.write(file, text.getBytes(latin1 ? StandardCharsets.ISO_8859_1 : StandardCharsets.UTF_8));
        SourceFile source;
        try {
            source = StarlCompiler.read(file);
        } catch (RejectedSourceException e) {
            return List.of(e.diagnostic());
        }
        return new StarlCompiler().generateJava(new SourceFile(name, source.text()), d -> { }).diagnostics();
    }

    /** The severity of a code in the page's table is the catalogue's (a warning is marked so in its heading too). */
    @Test
    void warningsAreMarkedInTheirHeadings() throws IOException {
        String text = Files.readString(PAGE);
        Set<DiagnosticCode> warnings = EnumSet.noneOf(DiagnosticCode.class);
        for (DiagnosticCode code : DiagnosticCode.values()) {
            Matcher heading = Pattern.compile("^### " + code.code() + "\\b.*$", Pattern.MULTILINE).matcher(text);
            assertThat(heading.find()).as("the heading of %s", code).isTrue();
            if (heading.group().contains("(warning)")) {
                warnings.add(code);
            }
        }
        assertThat(warnings).containsExactlyInAnyOrderElementsOf(Stream.of(DiagnosticCode.values())
                .filter(code -> !code.severity().label().equals("error")).toList());
    }
}
