package org.starl.sim.scenario;

import java.util.List;

/**
 * A scenario file exactly as it is laid out (docs/simulator.md), before defaults and checks: what
 * Jackson reads. Absent optional fields are null; {@link ScenarioLoader} applies defaults.
 */
record ScenarioFile(
        String name,
        String app,
        Long seed,
        Double until,
        World world,
        Inputs inputs,
        List<Robot> robots,
        Network network,
        Environment environment,
        List<Fault> faults,
        String stopWhen,
        List<String> record) {

    record World(List<Double> min, List<Double> max, List<Obstacle> obstacles, Boolean robotContact,
                 Boolean robotAvoidance) {
    }

    /**
     * One obstacle: a box ({@code min}, {@code max}), a polygon prism ({@code points},
     * {@code zmin}, {@code zmax}), or a ball or a column ({@code center}, {@code radiusMm}).
     */
    record Obstacle(String type, List<Double> min, List<Double> max,
                    List<List<Double>> points, Double zmin, Double zmax,
                    List<Double> center, Double radiusMm) {
    }

    record Inputs(List<List<Double>> waypoints) {
    }

    /** {@code count} is read as a long so that a huge one gets the message of the robots' limit. */
    record Robot(String platform, List<Double> start, Double heading, Long count,
                 String layout, Double spacingMm, Double radiusMm, String app, Params params) {
    }

    record Params(Double qdMm, Double dtS, Double radiusMm) {
    }

    record Network(Double delayMs, Double jitterMs, Double loss, Double duplicate, Double rangeMm) {
    }

    record Environment(Double windMps, Double gustMps, Double windDirectionDeg, Double positionNoiseMm,
                       Double sensingRangeMm) {
    }

    record Fault(Double at, Double until, String kind,
                 Integer robot, List<List<Integer>> groups) {
    }
}
