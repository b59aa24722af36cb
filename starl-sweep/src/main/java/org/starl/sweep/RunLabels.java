package org.starl.sweep;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.TreeSet;
import org.starl.sim.scenario.Scenario;

/** The table's words for what a run is: its program(s) and its team, by which the report groups runs. */
final class RunLabels {
    private RunLabels() {
    }

    /** The programs' file names, sorted, joined by {@code +}: {@code tour.starl}. */
    static String app(Scenario scenario) {
        TreeSet<String> apps = new TreeSet<>();
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.add(robot.app().getFileName().toString());
        }
        return String.join("+", apps);
    }

    /** Each platform with its number of robots, in the order they first appear: {@code irobot-create x2 + ardrone2 x1}. */
    static String team(Scenario scenario) {
        Map<String, Integer> counts = new LinkedHashMap<>();
        for (Scenario.RobotSpec robot : scenario.robots()) {
            counts.merge(robot.platform().name(), 1, Integer::sum);
        }
        StringBuilder team = new StringBuilder();
        for (Map.Entry<String, Integer> platform : counts.entrySet()) {
            team.append(team.length() == 0 ? "" : " + ").append(platform.getKey()).append(" x").append(platform.getValue());
        }
        return team.toString();
    }
}
