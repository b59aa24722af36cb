package org.starl.sim.check;

/**
 * The lines of traces that tests write by hand: a header of robots with q_d 50 mm, d_t 0.5 s and
 * radius 150 mm in the plane, and the events the checker reads, robot 0's unless said.
 */
final class HandWrittenTrace {
    private static final String ROBOT = "{\"id\":%d,\"platform\":\"p\",\"qdMm\":50,\"dtS\":0.5,\"radiusMm\":150,\"dims\":2}";

    private HandWrittenTrace() {
    }

    /** The header line of {@code robots} robots, ids from 0. */
    static String header(int robots) {
        StringBuilder list = new StringBuilder();
        for (int id = 0; id < robots; id++) {
            list.append(id == 0 ? "" : ",").append(String.format(ROBOT, id));
        }
        return "{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"t\",\"seed\":1,\"robots\":[" + list + "]}";
    }

    static String pos(double t, double x, double y) {
        return pos(0, t, x, y);
    }

    static String pos(int robot, double t, double x, double y) {
        return "{\"ev\":\"pos\",\"t\":" + t + ",\"robot\":" + robot + ",\"x\":" + x + ",\"y\":" + y
                + ",\"z\":0,\"yaw\":0}";
    }

    /** A {@code doReachAvoid} call to (x, y) with {@code unsafe}, a JSON list of obstacles. */
    static String call(double t, double x, double y, String unsafe) {
        return "{\"ev\":\"reachavoid\",\"t\":" + t + ",\"robot\":0,\"target\":{\"x\":" + x + ",\"y\":" + y
                + ",\"z\":0},\"unsafe\":" + unsafe + "}";
    }

    static String flags(double t, boolean active, boolean done, boolean failed) {
        return "{\"ev\":\"flags\",\"t\":" + t + ",\"robot\":0,\"active\":" + active + ",\"done\":" + done
                + ",\"failed\":" + failed + "}";
    }

    static String variable(int robot, double t, String name, String json) {
        return "{\"ev\":\"var\",\"t\":" + t + ",\"robot\":" + robot + ",\"name\":\"" + name + "\",\"value\":" + json + "}";
    }

    /** Robot 0's program stopped for good: the robot was stopped, say. */
    static String stopped(double t) {
        return "{\"ev\":\"stopped\",\"t\":" + t + ",\"robot\":0,\"reason\":\"the robot was stopped: interrupted\"}";
    }

    static String end(double t) {
        return end(t, "until");
    }

    static String end(double t, String reason) {
        return "{\"ev\":\"end\",\"t\":" + t + ",\"reason\":\"" + reason + "\"}";
    }
}
