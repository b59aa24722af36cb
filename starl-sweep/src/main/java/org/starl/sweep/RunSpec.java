package org.starl.sweep;

import java.nio.file.Path;
import java.util.List;

/**
 * One run of a sweep: which scenario with which settings and seed. The same sweep file always
 * gives the same runs in the same order, so a run's number names it on a resume and on a
 * cluster.
 *
 * @param run             its number, from 0
 * @param key             the scenario file, team, settings and seed as one JSON text: what a resume compares
 * @param scenarioNamed   the scenario file as the sweep file names it
 * @param scenarioFile    the scenario file
 * @param scenarioJson    the scenario's JSON with the run's settings applied
 * @param seed            the run's seed
 * @param parameterValues the values of the table's parameter columns, in their order
 * @param goal            what the run must do: the sweep's goal with its scenario's own conditions
 * @param programs        the programs its robots run, each once, in the order of the robots (found when
 *                        the sweep was loaded, so that nothing loads the scenario again to know them)
 */
public record RunSpec(int run, String key, String scenarioNamed, Path scenarioFile, String scenarioJson, long seed,
                      List<Object> parameterValues, Goal goal, List<Path> programs) {
}
