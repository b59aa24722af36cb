package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.starl.lang.diag.Diagnostic;
import org.starl.lang.diag.SourceFile;

/**
 * A misspelt name is a name error and nothing more: in valid programs that use every
 * construct, each name in turn is misspelt (a variable's, a function's, a type's ...), and
 * the compiler, which checks the types after name errors too, reports only name errors (N),
 * never a type error that only follows from the name it could not resolve.
 */
class NoFollowOnErrorsTest {
    private static final Set<String> KEYWORDS = Set.of("pre", "eff", "if", "then", "elseif", "else", "end", "for",
            "foreach", "in", "to", "while", "return", "fun", "sharedsw", "sharedmw", "atomic", "true", "false", "enum",
            "and", "or", "not", "pid");
    private static final Pattern NAME = Pattern.compile("(?<![\\w.\"])[A-Za-z_]\\w*");

    @Test
    void eachMisspeltNameOfTheTourAndTheSharedValuesIsANameErrorOnly() throws IOException {
        int withErrors = 0;
        for (String program : List.of("language-tour.starl", "shared-values.starl")) {
            String text = Files.readString(GoldenFiles.root().resolve("valid").resolve(program));
            Matcher name = NAME.matcher(text);
            while (name.find()) {
                if (KEYWORDS.contains(name.group()) || inCommentOrString(text, name.start())) {
                    continue;
                }
                String misspelt = text.substring(0, name.end()) + "Zq" + text.substring(name.end());
                List<Diagnostic> errors = new StarlCompiler().generateJava(new SourceFile(program, misspelt), d -> { })
                        .errors();
                withErrors += errors.isEmpty() ? 0 : 1;
                assertThat(errors).as("%s with '%s' on line %d misspelt", program, name.group(),
                        misspelt.substring(0, name.start()).lines().count())
                        .allSatisfy(d -> assertThat(d.code().code()).as(d.headline()).startsWith("N"));
            }
        }
        assertThat(withErrors).as("misspellings that are errors").isGreaterThan(150);
    }

    /** True if {@code at} is inside a comment or a string: then misspelling it changes nothing. */
    private static boolean inCommentOrString(String text, int at) {
        int lineStart = text.lastIndexOf('\n', at - 1) + 1;
        String before = text.substring(lineStart, at);
        int open = text.lastIndexOf("/*", at);
        return before.contains("//") || before.chars().filter(c -> c == '"').count() % 2 == 1
                || (open >= 0 && text.indexOf("*/", open) > at);
    }
}
