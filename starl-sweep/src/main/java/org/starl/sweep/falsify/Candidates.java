package org.starl.sweep.falsify;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.DoubleNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.List;

/**
 * The scenario of a point of the box: the base scenario with each parameter's value set at its
 * key path, and the variables the goal wants added to its {@code record} (so that the trace
 * holds their values for the robustness values to read).
 */
final class Candidates {
    private Candidates() {
    }

    /**
     * The scenario with {@code values} (one per parameter) and the {@code recorded} names.
     *
     * @throws IllegalArgumentException naming the parameter if its key path cannot be set in this scenario
     */
    static ObjectNode scenario(ObjectNode base, List<Parameter> parameters, double[] values, List<String> recorded) {
        ObjectNode tree = base.deepCopy();
        for (int i = 0; i < parameters.size(); i++) {
            String problem = parameters.get(i).path().apply(tree, DoubleNode.valueOf(values[i]));
            if (problem != null) {
                throw new IllegalArgumentException(problem);
            }
        }
        if (!recorded.isEmpty()) {
            JsonNode record = tree.get("record");
            // A record that is no list is the scenario loader's to refuse, at its place.
            if (record == null || record.isNull()) {
                record = tree.putArray("record");
            }
            if (record instanceof ArrayNode names) {
                for (String name : recorded) {
                    boolean there = false;
                    for (JsonNode present : names) {
                        there |= present.isTextual() && present.textValue().equals(name);
                    }
                    if (!there) {
                        names.add(name);
                    }
                }
            }
        }
        return tree;
    }
}
