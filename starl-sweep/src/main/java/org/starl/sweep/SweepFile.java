package org.starl.sweep;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.LinkedHashMap;
import java.util.List;

/**
 * A sweep file exactly as it is laid out (docs/sweeps.md), before checks: what Jackson reads.
 * Absent optional fields are null.
 */
record SweepFile(String name, List<String> scenarios, Seeds seeds, LinkedHashMap<String, List<String>> teams,
                 List<LinkedHashMap<String, List<JsonNode>>> axes, Goal goal) {

    /** The seeds {@code from} to {@code to}, both included. */
    record Seeds(Long from, Long to) {
    }

    /** What a run must do to meet the sweep's goal; every condition given must hold. */
    record Goal(String ended, Double allDoneWithinS, LinkedHashMap<String, JsonNode> variables, List<String> logged,
                Double smallestGapMmAtLeast, List<String> noViolations) {
    }
}
