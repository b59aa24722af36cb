package org.starl.bench;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.starl.runtime.control.ControllerFactory;
import org.starl.sweep.falsify.Search;
import org.starl.sweep.falsify.SearchException;
import org.starl.sweep.falsify.SearchLoader;

/**
 * A weakness planted for the falsifier to find: a scenario, the search of it that should find
 * the weakness within its budget, and the controller its robots run. The scenarios and searches
 * are the benchmark jar's copies of {@code examples/falsify} (and, for the planted controller,
 * of its own {@code falsify/leg-tolerance*.json}).
 *
 * @param name        what the figures call it, and the stem of its files
 * @param app         the bundled app its scenario runs
 * @param controllers the controllers of its robots: the runtime's, or a deliberately broken one
 * @param weakness    in words, what the search should find
 */
record PlantedWeakness(String name, String app, ControllerFactory controllers, String weakness) {
    private static final ObjectMapper JSON = new ObjectMapper();

    /** The three of the falsification benchmark and its test. */
    static final List<PlantedWeakness> ALL = List.of(
            new PlantedWeakness("leg-tolerance", "tour.starl", LegTolerantController.FACTORY,
                    "a controller that counts a target reached within 1.15 % of the leg's length sets done too "
                            + "early on long legs (D1)"),
            new PlantedWeakness("no-fly-wind", "no-fly.starl", ControllerFactory.REACH_AVOID,
                    "wind carries an AR.Drone 2 into the no-fly zone beside its path, so the call fails"),
            new PlantedWeakness("race-deadline", "waypoint-race.starl", ControllerFactory.REACH_AVOID,
                    "two Creates miss the race's 65 s deadline from some starts"));

    /**
     * Writes the scenario (with its app beside it) and its search file into {@code dir} and reads
     * the search.
     */
    Search load(Path dir) {
        try {
            if (!Files.exists(dir.resolve(app))) {
                // Weaknesses that run the same app share its copy.
                BundledApps.copy(app, dir);
            }
            Path scenario = dir.resolve(name + ".json");
            ObjectNode tree = (ObjectNode) JSON.readTree(resource(name + ".json"));
            // The example names its app from the repository's examples/falsify; here it lies beside the scenario.
            tree.put("app", app);
            Files.writeString(scenario, tree.toPrettyString());
            Path search = dir.resolve(name + ".search.json");
            Files.write(search, resource(name + ".search.json"));
            return new SearchLoader().load(search, scenario);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (SearchException e) {
            throw new IllegalStateException("the planted weakness " + name + " cannot be searched: " + e.getMessage(), e);
        }
    }

    private static byte[] resource(String file) throws IOException {
        try (InputStream in = PlantedWeakness.class.getResourceAsStream("/falsify/" + file)) {
            if (in == null) {
                throw new IllegalStateException("the file " + file + " is missing from the benchmark jar");
            }
            return in.readAllBytes();
        }
    }
}
