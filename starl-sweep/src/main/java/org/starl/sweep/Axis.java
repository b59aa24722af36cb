package org.starl.sweep;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;

/**
 * One axis of a sweep: key paths whose values are taken together (zipped), one tuple per step
 * of the axis. The axes of a sweep are crossed with each other, with the seeds and the scenarios.
 *
 * @param at     where the axis is in the sweep file ({@code axes[1]}), for errors
 * @param paths  the key paths, in the order the file gives them
 * @param values per path, its values; all of one length, the axis's
 */
record Axis(String at, List<KeyPath> paths, List<List<JsonNode>> values) {
    int size() {
        return values.get(0).size();
    }
}
