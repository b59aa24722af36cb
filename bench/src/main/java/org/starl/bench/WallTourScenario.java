package org.starl.bench;

import java.util.List;
import java.util.Locale;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;

/**
 * The paper's wall tour as a scenario for one platform, chosen from its parameters alone: an
 * aircraft ({@code dims} 3) flies the points at 1 m in the wind of
 * {@code examples/wall-tour-drone.json}, a ground robot drives them at z = 0 in still air.
 * Everything else is the same for every platform: world, wall, start, sensor noise, stop rule.
 */
final class WallTourScenario {
    static final double UNTIL_S = 120;
    static final double FLIGHT_ALTITUDE_MM = 1000;
    static final double WIND_MPS = 0.5;
    static final double GUST_MPS = 0.2;
    static final double WIND_DIRECTION_DEG = 90;
    static final double POSITION_NOISE_MM = 2;
    /** The tour's points in the plane, A to D. */
    private static final List<ItemPosition> POINTS = List.of(ItemPosition.of(1000, 1000), ItemPosition.of(4000, 1000),
            ItemPosition.of(4000, 2500), ItemPosition.of(1000, 2500));
    /** What the tour's points are called, in order. */
    static final List<String> NAMES = List.of("A", "B", "C", "D");

    private WallTourScenario() {
    }

    static boolean aircraft(PlatformParameters parameters) {
        return parameters.dims() == 3;
    }

    /** The tour's points at the height {@code parameters}' kind of robot visits them. */
    static List<ItemPosition> tour(PlatformParameters parameters) {
        double zMm = aircraft(parameters) ? FLIGHT_ALTITUDE_MM : 0;
        return POINTS.stream().map(p -> p.withZ(zMm)).toList();
    }

    /** The scenario file's text for {@code platform} running the app file {@code app}. */
    static String json(Platform platform, String app) {
        PlatformParameters parameters = platform.defaults();
        StringBuilder waypoints = new StringBuilder();
        for (ItemPosition p : tour(parameters)) {
            waypoints.append(waypoints.length() == 0 ? "" : ", ")
                    .append(String.format(Locale.ROOT, "[%s, %s, %s]", p.x(), p.y(), p.z()));
        }
        double windMps = aircraft(parameters) ? WIND_MPS : 0;
        double gustMps = aircraft(parameters) ? GUST_MPS : 0;
        return String.format(Locale.ROOT, """
                {"name": "wall-tour-%s", "app": "%s", "seed": 1, "until": %s,
                 "world": {"min": [0, 0, 0], "max": [5000, 3000, 3000],
                           "obstacles": [{"type": "box", "min": [2300, 0, 0], "max": [2700, 2000, 3000]}]},
                 "inputs": {"waypoints": [%s]},
                 "robots": [{"platform": "%s", "start": [600, 600, 0], "heading": 0.0}],
                 "environment": {"windMps": %s, "gustMps": %s, "windDirectionDeg": %s, "positionNoiseMm": %s},
                 "stopWhen": "allDone"}""",
                platform.name(), app, UNTIL_S, waypoints, platform.name(), windMps, gustMps,
                aircraft(parameters) ? WIND_DIRECTION_DEG : 0, POSITION_NOISE_MM);
    }
}
