package org.starl.bench;

import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.random.RandomSource;

/**
 * The small geometry on the simulator's hot paths, written out by hand, against JOML doing
 * the same: a point's distance to a segment ({@code Segments} against
 * {@code Intersectiond.findClosestPointOnLineSegment}), a point's clearance from a room of
 * obstacles ({@code Obstacles.distanceMm} against the same shapes on {@code Vector3d} and
 * {@code Vector2d}), and the AR.Drone model's resolution of its body-frame acceleration into
 * the world by its yaw ({@code DroneModel}'s cosine and sine against {@code Vector3d.rotateZ}
 * and {@code Quaterniond.rotationZ}). Each JOML form is also checked bit for bit against the
 * hand-written one: a simulated trace changes with any last bit, so only a form that gives
 * the same bits could replace one. The figures are nanoseconds a call, the best of several
 * interleaved rounds.
 */
public final class GeometryBenchmark implements Benchmark {
    static final int INPUTS = 100_000;
    private static final int ROUNDS = 12;
    private static final int WARM_UP_ROUNDS = 4;
    /** Where the passes' sums go, so that the JIT cannot drop the work. */
    static volatile double sink;

    @Override
    public String name() {
        return "geometry";
    }

    @Override
    public String description() {
        return "point-to-segment distance, obstacle clearance and the drone's yaw rotation: hand-written vs JOML, "
                + "speed and bit-identity";
    }

    @Override
    public List<Figure> run() {
        GeometryWorkloads work = new GeometryWorkloads(RandomSource.seeded(2026), INPUTS);
        List<Workload> kinds = new ArrayList<>();
        kinds.add(new Workload("segment distance 3-D, hand-written Segments.distanceMm", work::segmentsHand));
        kinds.add(new Workload("segment distance 3-D, JOML Intersectiond.findClosestPointOnLineSegment",
                work::segmentsJoml));
        kinds.add(new Workload("segment distance planar, hand-written Segments.planarDistanceMm",
                work::planarSegmentsHand));
        kinds.add(new Workload("segment distance planar, JOML (z = 0)", work::planarSegmentsJoml));
        kinds.add(new Workload("clearance from " + work.obstacleCount() + " obstacles, hand-written Obstacles.distanceMm",
                work::clearanceHand));
        kinds.add(new Workload("clearance from " + work.obstacleCount() + " obstacles, JOML Vector3d/Vector2d",
                work::clearanceJoml));
        kinds.add(new Workload("drone body-to-world by yaw, hand-written cos/sin", work::yawHand));
        kinds.add(new Workload("drone body-to-world by yaw, JOML Vector3d.rotateZ", work::yawJomlVector));
        kinds.add(new Workload("drone body-to-world by yaw, JOML Quaterniond.rotationZ().transform", work::yawJomlQuaternion));
        double[] best = bestInterleaved(kinds);
        List<Figure> figures = new ArrayList<>();
        for (int i = 0; i < kinds.size(); i++) {
            figures.add(new Figure(kinds.get(i).name + ", per call", best[i] / INPUTS * 1e9, "ns"));
        }
        figures.add(new Figure("segment distance 3-D: JOML / hand-written", best[1] / best[0], "x"));
        figures.add(new Figure("segment distance planar: JOML / hand-written", best[3] / best[2], "x"));
        figures.add(new Figure("clearance: JOML / hand-written", best[5] / best[4], "x"));
        figures.add(new Figure("yaw: JOML Vector3d.rotateZ / hand-written", best[7] / best[6], "x"));
        figures.add(new Figure("yaw: JOML Quaterniond / hand-written", best[8] / best[6], "x"));
        for (GeometryWorkloads.Comparison c : work.compare()) {
            figures.add(new Figure(c.what() + ": results whose bits differ from the hand-written", c.differing(),
                    "of " + c.count()));
            figures.add(new Figure(c.what() + ": of which NaN (a segment of no length)", c.notANumber(),
                    "of " + c.count()));
            figures.add(new Figure(c.what() + ": largest difference of the others", c.largestDifference(), c.unit()));
        }
        return figures;
    }

    /** One timed pass over all inputs; it returns a checksum so that the work cannot be optimised away. */
    private record Workload(String name, java.util.function.DoubleSupplier pass) {
    }

    /** Best seconds of one pass for each workload; the workloads take turns in each round, so load slows all alike. */
    private static double[] bestInterleaved(List<Workload> kinds) {
        double[] best = new double[kinds.size()];
        java.util.Arrays.fill(best, Double.MAX_VALUE);
        double checksum = 0;
        for (int round = 0; round < WARM_UP_ROUNDS + ROUNDS; round++) {
            for (int kind = 0; kind < kinds.size(); kind++) {
                Stopwatch stopwatch = Stopwatch.start();
                checksum += kinds.get(kind).pass().getAsDouble();
                double seconds = stopwatch.elapsedSeconds();
                if (round >= WARM_UP_ROUNDS) {
                    best[kind] = Math.min(best[kind], seconds);
                }
            }
        }
        sink = checksum;
        return best;
    }
}
