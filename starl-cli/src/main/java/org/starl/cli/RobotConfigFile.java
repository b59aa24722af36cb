package org.starl.cli;

import java.util.List;

/** A robot config file as written (docs/deployment.md); {@link RobotConfigLoader} checks and resolves it. */
record RobotConfigFile(Integer id, List<String> participants, String multicast, Integer robots, Integer port,
                       Integer group, GroupKeyFile groupKey, PlatformFile platform, FeedFile positions,
                       WorldFile world, InputsFile inputs, String trace) {

    record GroupKeyFile(String passphrase, String file) {
    }

    record PlatformFile(String name, String device, Integer baud, String address, Integer atPort, Integer navdataPort) {
    }

    record FeedFile(Integer port, String name, Double staleMs) {
    }

    record WorldFile(List<Double> min, List<Double> max, List<BoxFile> obstacles) {
    }

    record BoxFile(String type, List<Double> min, List<Double> max) {
    }

    record InputsFile(List<List<Double>> waypoints) {
    }
}
