package org.starl.sweep;

import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.databind.JsonNode;
import java.util.LinkedHashMap;
import java.util.List;

/**
 * A sweep file exactly as it is laid out (docs/sweeps.md), before checks: what Jackson reads.
 * Absent optional fields are null.
 */
record SweepFile(String name, List<ScenarioEntry> scenarios, Seeds seeds, LinkedHashMap<String, List<String>> teams,
                 List<LinkedHashMap<String, List<JsonNode>>> axes, Goal goal) {

    /**
     * One scenario of the sweep: its file, relative to the sweep file, and conditions of its own
     * that its runs' goal adds to the sweep's. Written as the file's name alone, or as
     * {@code {"file": ..., "goal": {...}}}.
     */
    record ScenarioEntry(String file, Goal goal) {
        @JsonCreator(mode = JsonCreator.Mode.DELEGATING)
        static ScenarioEntry named(String file) {
            return new ScenarioEntry(file, null);
        }
    }

    /** The seeds {@code from} to {@code to}, both included. */
    record Seeds(Long from, Long to) {
    }

    /** What a run must do to meet the sweep's goal; every condition given must hold. */
    record Goal(String ended, Double allDoneWithinS, LinkedHashMap<String, JsonNode> variables, List<String> logged,
                Double smallestGapMmAtLeast, List<String> noViolations) {
    }
}
