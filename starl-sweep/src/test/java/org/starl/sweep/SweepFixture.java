package org.starl.sweep;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A copy of the wall tour (its scenario and its program) in a directory of a test's own, laid out
 * as the repository lays them out, with sweep or search files beside it.
 */
public final class SweepFixture {
    /** The repository's root. */
    public static final Path REPOSITORY = Path.of("..").toAbsolutePath().normalize();

    private final Path dir;

    private SweepFixture(Path dir) {
        this.dir = dir;
    }

    /** {@code dir/examples/wall-tour.json} with {@code until} S seconds, and {@code dir/apps/reach-avoid-tour/tour.starl}. */
    public static SweepFixture wallTour(Path dir, double untilS) throws IOException {
        Path app = dir.resolve("apps/reach-avoid-tour/tour.starl");
        Files.createDirectories(app.getParent());
        Files.copy(REPOSITORY.resolve("apps/reach-avoid-tour/tour.starl"), app);
        Path examples = Files.createDirectories(dir.resolve("examples"));
        String scenario = Files.readString(REPOSITORY.resolve("examples/wall-tour.json"))
                .replace("\"until\": 120.0", "\"until\": " + untilS);
        Files.writeString(examples.resolve("wall-tour.json"), scenario);
        return new SweepFixture(dir);
    }

    /** The scenario file. */
    public Path scenario() {
        return dir.resolve("examples/wall-tour.json");
    }

    /** Writes {@code json} (a sweep or a search file) as {@code examples/NAME} and returns its path. */
    public Path file(String name, String json) throws IOException {
        return Files.writeString(dir.resolve("examples").resolve(name), json);
    }
}
