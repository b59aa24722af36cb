package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.starl.lang.diag.DiagnosticCode;

/** docs/language.md stays true to the code: its catalogue table lists every diagnostic as the compiler has it. */
class DocsTest {

    @Test
    void theReferenceListsEveryDiagnosticOfTheCatalogue() throws IOException {
        Path doc = Path.of("..", "docs", "language.md");
        String text = Files.readString(doc);
        for (DiagnosticCode code : DiagnosticCode.values()) {
            String row = "| " + code.code() + " | " + code.severity().label() + " | "
                    + code.template().replace("|", "\\|") + " |";
            assertThat(text).as("the row of %s in %s", code, doc).contains(row);
        }
    }
}
