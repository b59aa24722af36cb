package org.starl.sweep;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;

/**
 * One scenario a sweep varies: its file, as the sweep file names it and as a path, and its JSON
 * as a tree that each run's settings are applied to (on a copy).
 *
 * @param named what the sweep file calls it (relative to the sweep file), for the table
 * @param file  the file itself
 * @param goal  the goal of its runs: the sweep's, with the scenario's own conditions
 */
record BaseScenario(String named, Path file, ObjectNode tree, Goal goal) {
}
