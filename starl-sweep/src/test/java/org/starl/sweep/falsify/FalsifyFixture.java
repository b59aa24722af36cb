package org.starl.sweep.falsify;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The wall tour (one iRobot Create, four way-points, a wall) copied into a test's directory as
 * the repository lays it out, cut to {@code until} seconds, with search files beside it.
 */
final class FalsifyFixture {
    static final Path REPOSITORY = Path.of("..").toAbsolutePath().normalize();

    private final Path dir;

    private FalsifyFixture(Path dir) {
        this.dir = dir;
    }

    static FalsifyFixture wallTour(Path dir, double untilS) throws IOException {
        Path app = dir.resolve("apps/reach-avoid-tour/tour.starl");
        Files.createDirectories(app.getParent());
        Files.copy(REPOSITORY.resolve("apps/reach-avoid-tour/tour.starl"), app);
        Path examples = Files.createDirectories(dir.resolve("examples"));
        String scenario = Files.readString(REPOSITORY.resolve("examples/wall-tour.json"))
                .replace("\"until\": 120.0", "\"until\": " + untilS);
        Files.writeString(examples.resolve("wall-tour.json"), scenario);
        return new FalsifyFixture(dir);
    }

    Path scenario() {
        return dir.resolve("examples/wall-tour.json");
    }

    /** Writes {@code json} as {@code examples/NAME} and returns its path. */
    Path search(String name, String json) throws IOException {
        return Files.writeString(dir.resolve("examples").resolve(name), json);
    }
}
