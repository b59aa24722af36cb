package org.starl.cli;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;

/** A robot config file as written (docs/deployment.md); {@link RobotConfigLoader} checks and resolves it. */
record RobotConfigFile(Integer id, List<String> participants, String multicast, Integer robots, Integer port,
                       Integer group, GroupKeyFile groupKey, JsonNode platform, FeedFile positions,
                       WorldFile world, InputsFile inputs, String trace) {

    record GroupKeyFile(String passphrase, String file) {
    }


    record FeedFile(Integer port, String name, Double staleMs, List<String> team, Double bodyRadiusMm,
                    List<String> sources, Double maxSpeedMmPerS, Double otherMaxSpeedMmPerS, Double jitterMm) {
    }

    /** The obstacles stay trees: {@code ObstacleJson} reads every type a scenario takes. */
    record WorldFile(List<Double> min, List<Double> max, List<JsonNode> obstacles) {
    }

    record InputsFile(List<List<Double>> waypoints) {
    }
}
