package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.SourceFile;

/**
 * Random edits of the example programs (tokens and lines deleted, duplicated or swapped)
 * never make the compiler fail: every outcome is a compiled program or diagnostics with a
 * line and a column inside the source.
 */
class FuzzTest {
    private static final Pattern TOKEN = Pattern.compile(
            "\"(?:\\\\.|[^\"\\\\\\n])*\"|//[^\\n]*|[A-Za-z_][A-Za-z_0-9]*|\\d+(?:\\.\\d+)?(?:[eE][+-]?\\d+)?"
                    + "|&&|\\|\\||==|!=|<=|>=|\\+\\+|--|[-+*/%]=|\\s+|.");
    private static final List<String> EXAMPLES = List.of(read("formation.starl"), read("waypoint-race.starl"),
            read("language-tour.starl"));
    private static final StarlCompiler COMPILER = new StarlCompiler();

    private static String read(String name) {
        try {
            return StarlCompiler.read(GoldenFiles.root().resolve("valid").resolve(name)).text();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** One edit: what to do and where (an index taken modulo the number of tokens or lines). */
    record Edit(int kind, int at) {
    }

    @Provide
    Arbitrary<List<Edit>> edits() {
        Arbitrary<Edit> edit = Combinators.combine(Arbitraries.integers().between(0, 5),
                Arbitraries.integers().between(0, 100_000)).as(Edit::new);
        return edit.list().ofMinSize(1).ofMaxSize(4);
    }

    @Property(tries = 400)
    void editedProgramsGetDiagnosticsNeverAnInternalError(@ForAll("edits") List<Edit> edits,
                                                          @ForAll("example") int example) {
        String text = apply(EXAMPLES.get(example), edits);
        CompilationResult result = COMPILER.generateJava(new SourceFile("edited.starl", text), d -> { });
        checkOutcome(text, result);
    }

    /** Fewer tries, all the way through javac: what the front end accepts, javac must accept too. */
    @Property(tries = 40)
    void editedProgramsThatPassTheFrontEndAlsoPassJavac(@ForAll("edits") List<Edit> edits,
                                                        @ForAll("example") int example) {
        String text = apply(EXAMPLES.get(example), edits);
        CompilationResult result = COMPILER.compile(new SourceFile("edited.starl", text), d -> { });
        checkOutcome(text, result);
    }

    @Provide
    Arbitrary<Integer> example() {
        return Arbitraries.integers().between(0, EXAMPLES.size() - 1);
    }

    private static void checkOutcome(String text, CompilationResult result) {
        long lines = text.lines().count() + 1;
        if (!result.succeeded()) {
            assertThat(result.errors()).isNotEmpty();
        }
        for (Diagnostic d : result.diagnostics()) {
            assertThat(d.line()).as(d.headline()).isBetween(1, (int) lines);
            assertThat(d.column()).as(d.headline()).isPositive();
            assertThat(d.format()).contains("^");
        }
    }

    static String apply(String text, List<Edit> edits) {
        for (Edit edit : edits) {
            text = edit.kind() < 3 ? editTokens(text, edit) : editLines(text, edit);
        }
        return text;
    }

    private static String editTokens(String text, Edit edit) {
        List<String> tokens = new ArrayList<>();
        Matcher matcher = TOKEN.matcher(text);
        while (matcher.find()) {
            tokens.add(matcher.group());
        }
        List<Integer> significant = new ArrayList<>();
        for (int i = 0; i < tokens.size(); i++) {
            if (!tokens.get(i).isBlank()) {
                significant.add(i);
            }
        }
        if (significant.size() < 2) {
            return text;
        }
        int pick = edit.at() % significant.size();
        int at = significant.get(pick);
        switch (edit.kind()) {
            case 0 -> tokens.remove(at);
            case 1 -> tokens.add(at, tokens.get(at) + " ");
            default -> {
                int other = significant.get((pick + 1) % significant.size());
                String swap = tokens.get(at);
                tokens.set(at, tokens.get(other));
                tokens.set(other, swap);
            }
        }
        return String.join("", tokens);
    }

    private static String editLines(String text, Edit edit) {
        List<String> lines = new ArrayList<>(List.of(text.split("\n", -1)));
        if (lines.size() < 2) {
            return text;
        }
        int at = edit.at() % lines.size();
        switch (edit.kind()) {
            case 3 -> lines.remove(at);
            case 4 -> lines.add(at, lines.get(at));
            default -> {
                int other = (at + 1) % lines.size();
                String swap = lines.get(at);
                lines.set(at, lines.get(other));
                lines.set(other, swap);
            }
        }
        return String.join("\n", lines);
    }
}
