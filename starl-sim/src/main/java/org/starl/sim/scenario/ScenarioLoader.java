package org.starl.sim.scenario;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import org.starl.json.JsonLocator;
import org.starl.json.StrictJson;
import org.starl.sim.json.StrictRecords;

/**
 * Reads a scenario file (docs/simulator.md) strictly: an unknown key, a wrong type, a missing key,
 * a missing file, a name that resolves to nothing or a layout that cannot fit is a
 * {@link ScenarioException} naming the file, the line and the key's path. This class reads the
 * JSON (the file under its size limit, the streaming pass of {@link ScenarioScan}, the strict
 * binding to {@link ScenarioFile}); {@link ScenarioResolver} applies the defaults, which cover
 * everything but {@code app} and {@code robots}, and makes the checks.
 */
public final class ScenarioLoader {
    /** The one factory of both reads, the streaming one and Jackson's: it enforces the reader's limits. */
    private static final JsonFactory FACTORY = ScenarioLimits.READ_LIMITS.newFactory();

    /** The strict reading of the file, its errors as scenario errors. */
    private static final StrictJson<ScenarioException> JSON = new StrictJson<>(FACTORY, ScenarioException::new);
    /** Its binding to {@link ScenarioFile}. */
    private static final StrictRecords<ScenarioException> RECORDS = new StrictRecords<>(JSON);

    /** Loads and checks {@code file}. */
    public Scenario load(Path file) throws ScenarioException {
        return load(file, read(file));
    }

    /**
     * Loads and checks {@code json} as if it were the text of {@code file}: the file names the
     * scenario in messages, and its programs are found relative to the file's directory. A
     * sweep loads each run's scenario this way, its values overridden.
     */
    public Scenario load(Path file, String json) throws ScenarioException {
        if (json.isBlank()) {
            throw new ScenarioException(file, 1, 1, "", "the file is empty; a scenario is a JSON object");
        }
        // The streaming pass finds syntax errors and sizes beyond the limits before any key is interpreted.
        ScenarioScan.check(file, json, FACTORY);
        ScenarioFile raw = parse(file, json);
        if (raw == null) {
            throw new ScenarioException(file, 1, 1, "", "a scenario is a JSON object, not null");
        }
        // The obstacles are read from the tree (ObstacleJson, shared with the trace reader) once
        // the binding has checked their keys and types.
        JsonNode obstacles = raw.world() != null && raw.world().obstacles() != null
                ? JSON.tree(file, json).path("world").path("obstacles") : null;
        return new ScenarioResolver(file, new JsonLocator(FACTORY, json)).resolve(raw, obstacles);
    }

    private static String read(Path file) throws ScenarioException {
        return JSON.read(file, ScenarioLimits.MAX_FILE_BYTES, "a scenario has at most %,d (16 MiB)");
    }

    private ScenarioFile parse(Path file, String json) throws ScenarioException {
        return RECORDS.parse(file, json, ScenarioFile.class);
    }
}
