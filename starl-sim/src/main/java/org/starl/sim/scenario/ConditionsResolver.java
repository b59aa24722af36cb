package org.starl.sim.scenario;

import java.util.ArrayList;
import java.util.List;

/**
 * The conditions a scenario's robots run in, with their defaults: the network (delay, jitter,
 * loss, duplication, range), the environment (wind, gusts, position noise, sensing range) and
 * the faults (crashes and partitions of robots that exist).
 */
final class ConditionsResolver {
    static final double DEFAULT_DELAY_MS = 15;
    static final double DEFAULT_JITTER_MS = 5;

    private final ScenarioKeys keys;

    ConditionsResolver(ScenarioKeys keys) {
        this.keys = keys;
    }

    Scenario.NetworkSpec network(ScenarioFile.Network raw) throws ScenarioException {
        double delay = keys.within(raw == null ? null : raw.delayMs(), DEFAULT_DELAY_MS, "network.delayMs", 0,
                ScenarioLimits.MAX_DELAY_MS, "milliseconds");
        double jitter = raw != null && raw.jitterMs() != null ? raw.jitterMs() : DEFAULT_JITTER_MS;
        double loss = raw != null && raw.loss() != null ? raw.loss() : 0;
        double duplicate = raw != null && raw.duplicate() != null ? raw.duplicate() : 0;
        Double range = raw != null ? raw.rangeMm() : null;
        if (!(jitter >= 0 && jitter <= delay)) {
            throw keys.error("network.jitterMs", "must lie between 0 and delayMs (" + delay + "), not " + jitter);
        }
        keys.probability(loss, "network.loss");
        keys.probability(duplicate, "network.duplicate");
        if (range != null && !(range > 0 && range <= ScenarioLimits.MAX_COORDINATE_MM)) {
            throw keys.error("network.rangeMm", "must be a positive distance in millimetres, at most "
                    + ScenarioKeys.plain(ScenarioLimits.MAX_COORDINATE_MM) + ", or null for no limit; not " + range);
        }
        return new Scenario.NetworkSpec(delay, jitter, loss, duplicate, range);
    }

    Scenario.EnvironmentSpec environment(ScenarioFile.Environment raw) throws ScenarioException {
        if (raw != null && raw.windMps() != null && raw.windMps() < 0) {
            throw keys.error("environment.windMps", "must not be negative (set windDirectionDeg for the direction)");
        }
        double wind = keys.within(raw == null ? null : raw.windMps(), 0, "environment.windMps", 0,
                ScenarioLimits.MAX_WIND_MPS, "metres per second");
        double gust = keys.within(raw == null ? null : raw.gustMps(), 0, "environment.gustMps", 0,
                ScenarioLimits.MAX_WIND_MPS, "metres per second");
        double direction = keys.within(raw == null ? null : raw.windDirectionDeg(), 0, "environment.windDirectionDeg",
                -360, 360, "degrees");
        double noise = keys.within(raw == null ? null : raw.positionNoiseMm(), 0, "environment.positionNoiseMm", 0,
                ScenarioLimits.MAX_POSITION_NOISE_MM, "millimetres");
        Double sensing = raw == null ? null : raw.sensingRangeMm();
        if (sensing != null && !(sensing > 0 && sensing <= ScenarioLimits.MAX_COORDINATE_MM)) {
            throw keys.error("environment.sensingRangeMm", "must be a positive number of millimetres, at most "
                    + ScenarioKeys.plain(ScenarioLimits.MAX_COORDINATE_MM) + ", not " + sensing + " (leave it out for no limit)");
        }
        return new Scenario.EnvironmentSpec(wind, gust, Math.toRadians(direction), noise, sensing);
    }

    /** The faults {@code raw} of a run of {@code robots} robots. */
    List<Scenario.FaultSpec> faults(List<ScenarioFile.Fault> raw, int robots) throws ScenarioException {
        List<Scenario.FaultSpec> faults = new ArrayList<>();
        if (raw == null) {
            return faults;
        }
        for (int i = 0; i < raw.size(); i++) {
            ScenarioFile.Fault fault = raw.get(i);
            String keyPath = "faults[" + i + "]";
            keys.within(fault.at(), 0, keyPath + ".at", 0, ScenarioLimits.MAX_TIME_S, "seconds");
            switch (fault.kind()) {
                case "crash" -> {
                    if (fault.robot() == null) {
                        throw keys.error(keyPath, "a crash names its 'robot'");
                    }
                    if (fault.robot() < 0 || fault.robot() >= robots) {
                        throw keys.error(keyPath + ".robot", "there is no robot " + fault.robot() + "; robots are 0.."
                                + (robots - 1));
                    }
                    if (fault.groups() != null || fault.until() != null) {
                        throw keys.error(keyPath, "a crash is for good: it has 'at' and 'robot' only");
                    }
                    faults.add(new Scenario.Crash(fault.at(), fault.robot()));
                }
                case "partition" -> faults.add(partition(fault, keyPath, robots));
                default -> throw keys.error(keyPath + ".kind", "unknown fault '" + fault.kind()
                        + "'; known faults: crash, partition");
            }
        }
        return faults;
    }

    private Scenario.Partition partition(ScenarioFile.Fault fault, String keyPath, int robots)
            throws ScenarioException {
        if (fault.until() == null || fault.until() <= fault.at()) {
            throw keys.error(keyPath + ".until", "a partition needs an 'until' later than its 'at'");
        }
        keys.within(fault.until(), 0, keyPath + ".until", 0, ScenarioLimits.MAX_TIME_S, "seconds");
        if (fault.groups() == null || fault.groups().size() < 2) {
            throw keys.error(keyPath + ".groups", "a partition needs at least two groups of robot ids");
        }
        if (fault.robot() != null) {
            throw keys.error(keyPath + ".robot", "a partition has 'groups', not 'robot'");
        }
        boolean[] seen = new boolean[robots];
        for (int g = 0; g < fault.groups().size(); g++) {
            if (fault.groups().get(g) == null) {
                throw keys.error(keyPath + ".groups[" + g + "]", "a group is a list of robot ids, not null");
            }
            for (Integer id : fault.groups().get(g)) {
                String at = keyPath + ".groups[" + g + "]";
                if (id == null || id < 0 || id >= robots) {
                    throw keys.error(at, "there is no robot " + id + "; robots are 0.." + (robots - 1));
                }
                if (seen[id]) {
                    throw keys.error(at, "robot " + id + " is in two groups");
                }
                seen[id] = true;
            }
        }
        return new Scenario.Partition(fault.at(), fault.until(), fault.groups());
    }
}
