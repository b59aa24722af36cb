package org.starl.bench;

import java.util.Locale;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.PlatformParameters;

/**
 * An antipodal swap as a scenario: {@code n} robots of one platform evenly on a circle round
 * the world's centre, each running {@code apps/antipodal-swap/swap.starl} (to the point
 * opposite its start). The circle is 2 m in radius, or larger when the robots would otherwise
 * start closer than 300 mm apart. An aircraft ({@code dims} 3) flies at 1 m in the wall
 * tour's wind; a ground robot drives in still air; 2 mm of sensor noise for both.
 */
final class SwapScenario {
    static final double UNTIL_S = 240;
    private static final double MIN_CIRCLE_RADIUS_MM = 2000;
    private static final double START_GAP_MM = 300;
    private static final double BORDER_MM = 1500;

    private SwapScenario() {
    }

    /** The circle's radius for {@code n} robots of radius {@code radiusMm}, a multiple of 100 mm. */
    static double circleRadiusMm(int n, double radiusMm) {
        double fit = (2 * radiusMm + START_GAP_MM) / (2 * Math.sin(Math.PI / n));
        return Math.ceil(Math.max(MIN_CIRCLE_RADIUS_MM, fit) / 100) * 100;
    }

    /**
     * The scenario file's text.
     *
     * @param others true for the swap itself; false for the baseline, in which robots pass
     *               through each other and do not avoid: every leg straight and unobstructed
     */
    static String json(Platform platform, int n, String app, boolean others) {
        PlatformParameters parameters = platform.defaults();
        boolean aircraft = WallTourScenario.aircraft(parameters);
        double circle = circleRadiusMm(n, parameters.radiusMm());
        double side = 2 * (circle + BORDER_MM);
        double centre = side / 2;
        return String.format(Locale.ROOT, """
                {"name": "swap-%s-%d", "app": "%s", "seed": 1, "until": %s,
                 "world": {"min": [0, 0, 0], "max": [%s, %s, 3000], "robotContact": %s, "robotAvoidance": %s},
                 "inputs": {"waypoints": [[%s, %s, %s]]},
                 "robots": [{"platform": "%s", "count": %d, "layout": "circle", "radiusMm": %s}],
                 "network": {"delayMs": 15, "jitterMs": 5, "loss": 0.1},
                 "environment": {"windMps": %s, "gustMps": %s, "windDirectionDeg": %s, "positionNoiseMm": %s},
                 "stopWhen": "allDone"}""",
                platform.name(), n, app, UNTIL_S, side, side, others, others, centre, centre,
                aircraft ? WallTourScenario.FLIGHT_ALTITUDE_MM : 0, platform.name(), n, circle,
                aircraft ? WallTourScenario.WIND_MPS : 0, aircraft ? WallTourScenario.GUST_MPS : 0,
                aircraft ? WallTourScenario.WIND_DIRECTION_DEG : 0, WallTourScenario.POSITION_NOISE_MM);
    }
}
