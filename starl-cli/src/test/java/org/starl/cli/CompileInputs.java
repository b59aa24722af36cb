package org.starl.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The programs the compile command's tests compile, copied into a test's folder: the paper's
 * formation, which compiles, and a program with one error (a misspelt variable).
 */
record CompileInputs(Path good, Path bad) {
    static CompileInputs in(Path dir) throws IOException {
        Path good = Files.copy(Path.of("..", "apps", "formation", "formation.starl"), dir.resolve("formation.starl"));
        Path bad = Files.writeString(dir.resolve("bad.starl"),
                "target: ItemPosition\n\ngo()\n    pre true\n    eff doReachAvoid(tagret, 0)\n");
        return new CompileInputs(good, bad);
    }
}
