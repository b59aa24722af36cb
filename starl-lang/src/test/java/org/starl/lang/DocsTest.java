package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.starl.lang.diag.SourceFile;

/**
 * docs/language.md stays true to the code: it sends readers to the diagnostics reference, and
 * its follow-the-leader example is the app and compiles.
 */
class DocsTest {

    @Test
    void theDiagnosticsAreListedInTheirReferenceWhichTheGuideLinks() throws IOException {
        String text = Files.readString(Path.of("..", "docs", "language.md"));
        // The catalogue is docs/reference/diagnostics.md (DiagnosticsReferenceTest); the guide points there.
        assertThat(text).contains("](reference/diagnostics.md)");
        assertThat(text).doesNotContain("| N01 | error |");
    }

    @Test
    void theFollowTheLeaderExampleIsTheAppAndCompiles() throws IOException {
        String text = Files.readString(Path.of("..", "docs", "language.md"));
        int heading = text.indexOf("#### Example: follow the leader");
        assertThat(heading).as("the example's heading").isPositive();
        int start = text.indexOf("```\n", heading) + 4;
        String example = text.substring(start, text.indexOf("```", start));
        Path app = Path.of("..", "apps", "follow-the-leader", "follow.starl");
        assertThat(example).isEqualTo(Files.readString(app));
        StringBuilder errors = new StringBuilder();
        CompilationResult result = new StarlCompiler().compile(new SourceFile("follow.starl", example),
                d -> errors.append(d.format()).append('\n'));
        assertThat(result.succeeded()).as("compiles:\n%s", errors).isTrue();
        assertThat(result.diagnostics()).as("no warnings either").isEmpty();
    }
}
