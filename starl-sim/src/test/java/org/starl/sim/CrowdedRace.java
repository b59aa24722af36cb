package org.starl.sim;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The bundled way-point race with the controllers' collision avoidance off: the robots crowd
 * each way-point and touch, which is what tests of contact reporting need (with avoidance on,
 * as the race ships, they keep apart).
 */
public final class CrowdedRace {
    private static final Path EXAMPLES = Path.of("..", "examples").toAbsolutePath().normalize();

    private CrowdedRace() {
    }

    /** Writes the scenario into {@code dir} and returns its path. */
    public static Path write(Path dir) throws IOException {
        ObjectMapper json = new ObjectMapper();
        ObjectNode scenario = (ObjectNode) json.readTree(EXAMPLES.resolve("waypoint-race.json").toFile());
        scenario.put("app", EXAMPLES.resolve(scenario.get("app").asText()).normalize().toString());
        ((ObjectNode) scenario.get("world")).put("robotAvoidance", false);
        Path file = dir.resolve("crowded-race.json");
        Files.writeString(file, json.writeValueAsString(scenario));
        return file;
    }
}
