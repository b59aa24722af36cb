package org.starl.spark;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A copy of the wall tour (its scenario, shortened to {@code until} 20 s, and its program) in a
 * test's directory, laid out as the repository lays them out, with a sweep file of 2 seeds
 * times 2 values of {@code network.loss} beside the scenario.
 */
final class WallTourSweep {
    private static final Path REPOSITORY = Path.of("..").toAbsolutePath().normalize();

    private WallTourSweep() {
    }

    /** Writes the files under {@code dir} and returns the sweep file, {@code dir/examples/tour.sweep.json}. */
    static Path in(Path dir) throws IOException {
        Path app = dir.resolve("apps/reach-avoid-tour/tour.starl");
        Files.createDirectories(app.getParent());
        Files.copy(REPOSITORY.resolve("apps/reach-avoid-tour/tour.starl"), app);
        Path examples = Files.createDirectories(dir.resolve("examples"));
        String scenario = Files.readString(REPOSITORY.resolve("examples/wall-tour.json"));
        if (!scenario.contains("\"until\": 120.0")) {
            throw new IllegalStateException("examples/wall-tour.json no longer says \"until\": 120.0");
        }
        Files.writeString(examples.resolve("wall-tour.json"), scenario.replace("\"until\": 120.0", "\"until\": 20.0"));
        return Files.writeString(examples.resolve("tour.sweep.json"), """
                {"name": "tour-loss",
                 "scenarios": ["wall-tour.json"],
                 "seeds": {"from": 1, "to": 2},
                 "axes": [{"network.loss": [0, 0.3]}],
                 "goal": {"noViolations": ["D1", "D2", "F1", "F2", "A1"]}}
                """);
    }
}
