package org.starl.cli;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.networknt.schema.Schema;
import com.networknt.schema.SchemaRegistry;
import com.networknt.schema.SpecificationVersion;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

/** The trace format's JSON Schema, docs/reference/trace.schema.json, for the tests that hold traces to it. */
final class TraceSchema {
    private static final ObjectMapper JSON = new ObjectMapper();
    private static final Path FILE = Path.of("..", "docs", "reference", "trace.schema.json").toAbsolutePath().normalize();
    private static final JsonNode DOCUMENT = read();
    private static final Schema SCHEMA = SchemaRegistry.withDefaultDialect(SpecificationVersion.DRAFT_2020_12)
            .getSchema(DOCUMENT);

    private TraceSchema() {
    }

    /** The schema's verdict on one line: empty if it is valid, else what is wrong. */
    static List<String> errors(JsonNode line) {
        List<String> errors = new ArrayList<>();
        SCHEMA.validate(line).forEach(error -> errors.add(error.toString()));
        return errors;
    }

    /** Every invalid line of {@code trace}, with its number and text and what is wrong. */
    static List<String> invalidLines(Path trace) throws IOException {
        List<String> invalid = new ArrayList<>();
        long number = 0;
        for (String text : Files.readAllLines(trace)) {
            number++;
            List<String> errors = errors(JSON.readTree(text));
            if (!errors.isEmpty()) {
                invalid.add(trace.getFileName() + ":" + number + ": " + errors + " in " + text);
            }
        }
        return invalid;
    }

    /** The events the schema defines. */
    static Set<String> definedEvents() {
        Set<String> defined = new TreeSet<>();
        DOCUMENT.get("allOf").forEach(rule -> defined.add(rule.at("/if/properties/ev/const").asText()));
        return defined;
    }

    private static JsonNode read() {
        try {
            return JSON.readTree(FILE.toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
