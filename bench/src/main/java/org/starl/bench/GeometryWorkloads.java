package org.starl.bench;

import java.util.ArrayList;
import java.util.List;
import org.joml.Intersectiond;
import org.joml.Quaterniond;
import org.joml.Vector2d;
import org.joml.Vector3d;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.PlanarPoint;
import org.starl.runtime.geom.PrismObstacle;
import org.starl.runtime.geom.RoundObstacle;
import org.starl.runtime.geom.Segments;
import org.starl.runtime.random.RandomSource;

/**
 * The inputs of {@link GeometryBenchmark} and each of its passes, hand-written and JOML: one
 * pass computes every input once and returns the sum, so that nothing is optimised away.
 * The JOML forms reuse their vectors, as a hot path would.
 */
final class GeometryWorkloads {
    private final int count;
    private final double[] px;
    private final double[] py;
    private final double[] pz;
    private final double[] ax;
    private final double[] ay;
    private final double[] az;
    private final double[] bx;
    private final double[] by;
    private final double[] bz;
    private final ItemPosition[] points;
    private final ItemPosition[] starts;
    private final ItemPosition[] ends;
    private final double[] forward;
    private final double[] right;
    private final double[] yaw;
    private final Obstacles room;
    private final Vector3d closest = new Vector3d();
    private final Vector3d body = new Vector3d();
    private final Quaterniond rotation = new Quaterniond();
    private final Vector3d low = new Vector3d();
    private final Vector3d high = new Vector3d();
    private final double[] world = new double[2];

    GeometryWorkloads(RandomSource random, int count) {
        this.count = count;
        px = new double[count];
        py = new double[count];
        pz = new double[count];
        ax = new double[count];
        ay = new double[count];
        az = new double[count];
        bx = new double[count];
        by = new double[count];
        bz = new double[count];
        points = new ItemPosition[count];
        starts = new ItemPosition[count];
        ends = new ItemPosition[count];
        forward = new double[count];
        right = new double[count];
        yaw = new double[count];
        for (int i = 0; i < count; i++) {
            px[i] = random.nextDouble(0, 5000);
            py[i] = random.nextDouble(0, 3000);
            pz[i] = random.nextDouble(0, 3000);
            ax[i] = random.nextDouble(0, 5000);
            ay[i] = random.nextDouble(0, 3000);
            az[i] = random.nextDouble(0, 3000);
            // A planner's legs: mostly a few metres long, one in a hundred of no length.
            boolean point = i % 100 == 0;
            bx[i] = point ? ax[i] : random.nextDouble(0, 5000);
            by[i] = point ? ay[i] : random.nextDouble(0, 3000);
            bz[i] = point ? az[i] : random.nextDouble(0, 3000);
            points[i] = new ItemPosition(px[i], py[i], pz[i]);
            starts[i] = new ItemPosition(ax[i], ay[i], az[i]);
            ends[i] = new ItemPosition(bx[i], by[i], bz[i]);
            // The model's body-frame accelerations: up to a 12° tilt of 1 g, any heading.
            forward[i] = random.nextDouble(-2100, 2100);
            right[i] = random.nextDouble(-2100, 2100);
            yaw[i] = random.nextDouble(-Math.PI, Math.PI);
        }
        List<Obstacle> obstacles = new ArrayList<>();
        for (int i = 0; i < 4; i++) {
            double x = random.nextDouble(0, 4500);
            double y = random.nextDouble(0, 2500);
            obstacles.add(new BoxObstacle(new ItemPosition(x, y, 0), new ItemPosition(x + 400, y + 300, 3000)));
        }
        for (int i = 0; i < 3; i++) {
            obstacles.add(RoundObstacle.ball(new ItemPosition(random.nextDouble(0, 5000), random.nextDouble(0, 3000),
                    random.nextDouble(500, 2500)), 250));
            obstacles.add(RoundObstacle.column(new ItemPosition(random.nextDouble(0, 5000),
                    random.nextDouble(0, 3000), 0), 200));
        }
        for (int i = 0; i < 2; i++) {
            double cx = random.nextDouble(500, 4500);
            double cy = random.nextDouble(500, 2500);
            List<PlanarPoint> hexagon = new ArrayList<>();
            for (int k = 0; k < 6; k++) {
                hexagon.add(new PlanarPoint(cx + 300 * Math.cos(k * Math.PI / 3), cy + 300 * Math.sin(k * Math.PI / 3)));
            }
            obstacles.add(new PrismObstacle(hexagon, 0, 2000));
        }
        room = new Obstacles(obstacles);
    }

    int obstacleCount() {
        return room.items().size();
    }

    double segmentsHand() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            sum += Segments.distanceMm(points[i], starts[i], ends[i], 3);
        }
        return sum;
    }

    double segmentsJoml() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            sum += segmentJoml(i);
        }
        return sum;
    }

    /** Read from the same positions as the hand-written form, so that both pay the same memory traffic. */
    private double segmentJoml(int i) {
        ItemPosition p = points[i];
        ItemPosition a = starts[i];
        ItemPosition b = ends[i];
        Intersectiond.findClosestPointOnLineSegment(a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), p.x(), p.y(), p.z(),
                closest);
        return closest.distance(p.x(), p.y(), p.z());
    }

    double planarSegmentsHand() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            sum += Segments.planarDistanceMm(px[i], py[i], ax[i], ay[i], bx[i], by[i]);
        }
        return sum;
    }

    double planarSegmentsJoml() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            sum += planarSegmentJoml(i);
        }
        return sum;
    }

    private double planarSegmentJoml(int i) {
        Intersectiond.findClosestPointOnLineSegment(ax[i], ay[i], 0, bx[i], by[i], 0, px[i], py[i], 0, closest);
        return Vector2d.distance(closest.x, closest.y, px[i], py[i]);
    }

    double clearanceHand() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            sum += room.distanceMm(points[i], 3);
        }
        return sum;
    }

    double clearanceJoml() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            sum += clearanceJoml(i);
        }
        return sum;
    }

    /** The same shapes' distances as Obstacles.distanceMm in 3-D, through JOML's vectors, from the same position. */
    private double clearanceJoml(int i) {
        ItemPosition p = points[i];
        return clearanceJoml(p.x(), p.y(), p.z());
    }

    private double clearanceJoml(double x, double y, double z) {
        double best = Double.POSITIVE_INFINITY;
        for (Obstacle obstacle : room.items()) {
            double d;
            if (obstacle instanceof BoxObstacle box) {
                low.set(box.min().x(), box.min().y(), box.min().z());
                high.set(box.max().x(), box.max().y(), box.max().z());
                d = closest.set(x, y, z).max(low).min(high).distance(x, y, z);
            } else if (obstacle instanceof RoundObstacle round) {
                ItemPosition c = round.center();
                double fromCenter = round.column() ? Vector2d.distance(c.x(), c.y(), x, y)
                        : Vector3d.distance(c.x(), c.y(), c.z(), x, y, z);
                d = Math.max(0, fromCenter - round.radiusMm());
            } else {
                PrismObstacle prism = (PrismObstacle) obstacle;
                double planar = contains(prism.corners(), x, y) ? 0 : prismEdgesJoml(prism.corners(), x, y);
                double dz = z < prism.zMinMm() ? prism.zMinMm() - z
                        : z > prism.zMaxMm() ? z - prism.zMaxMm() : 0;
                d = Vector2d.length(planar, dz);
            }
            best = Math.min(best, d);
        }
        return best;
    }

    private double prismEdgesJoml(List<PlanarPoint> corners, double x, double y) {
        double best = Double.POSITIVE_INFINITY;
        for (int k = 0, j = corners.size() - 1; k < corners.size(); j = k++) {
            PlanarPoint a = corners.get(j);
            PlanarPoint b = corners.get(k);
            Intersectiond.findClosestPointOnLineSegment(a.x(), a.y(), 0, b.x(), b.y(), 0, x, y, 0, closest);
            best = Math.min(best, Vector2d.distance(closest.x, closest.y, x, y));
        }
        return best;
    }

    /** The even-odd rule as PrismObstacle has it (JOML has no point-in-polygon test for doubles' lists). */
    private static boolean contains(List<PlanarPoint> corners, double x, double y) {
        boolean inside = false;
        for (int i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
            PlanarPoint a = corners.get(i);
            PlanarPoint b = corners.get(j);
            if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) {
                inside = !inside;
            }
        }
        return inside;
    }

    double yawHand() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            yawHand(i);
            sum += world[0] + world[1];
        }
        return sum;
    }

    /**
     * DroneModel's resolution of the body-frame acceleration (forward, right) into the world
     * by the yaw, as its Dynamics writes it: the cosine and sine once, then
     * {@code forward cos ψ + right sin ψ} and {@code forward sin ψ − right cos ψ}.
     */
    private void yawHand(int i) {
        double cosYaw = Math.cos(yaw[i]);
        double sinYaw = Math.sin(yaw[i]);
        world[0] = forward[i] * cosYaw + right[i] * sinYaw;
        world[1] = forward[i] * sinYaw - right[i] * cosYaw;
    }

    double yawJomlVector() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            yawJomlVector(i);
            sum += body.x + body.y;
        }
        return sum;
    }

    /** The body frame's x forward, y left (so right is −y), z up, turned about z by the yaw. */
    private void yawJomlVector(int i) {
        body.set(forward[i], -right[i], 0).rotateZ(yaw[i]);
    }

    double yawJomlQuaternion() {
        double sum = 0;
        for (int i = 0; i < count; i++) {
            yawJomlQuaternion(i);
            sum += body.x + body.y;
        }
        return sum;
    }

    private void yawJomlQuaternion(int i) {
        rotation.rotationZ(yaw[i]).transform(forward[i], -right[i], 0, body);
    }

    /**
     * How often and by how much each JOML form's results differ from the hand-written ones;
     * {@code notANumber} counts the JOML results that are NaN where the hand-written are not.
     */
    record Comparison(String what, int differing, int notANumber, int count, double largestDifference, String unit) {
    }

    List<Comparison> compare() {
        List<Comparison> out = new ArrayList<>();
        Tally segments = new Tally();
        Tally planar = new Tally();
        Tally clearance = new Tally();
        Tally rotateZ = new Tally();
        Tally quaternion = new Tally();
        for (int i = 0; i < count; i++) {
            segments.add(Segments.distanceMm(points[i], starts[i], ends[i], 3), segmentJoml(i));
            planar.add(Segments.planarDistanceMm(px[i], py[i], ax[i], ay[i], bx[i], by[i]), planarSegmentJoml(i));
            clearance.add(room.distanceMm(points[i], 3), clearanceJoml(i));
            yawHand(i);
            yawJomlVector(i);
            rotateZ.add(world[0], body.x, world[1], body.y);
            yawJomlQuaternion(i);
            quaternion.add(world[0], body.x, world[1], body.y);
        }
        out.add(segments.result("segment distance 3-D", count, "1e-9 mm"));
        out.add(planar.result("segment distance planar", count, "1e-9 mm"));
        out.add(clearance.result("clearance", count, "1e-9 mm"));
        out.add(rotateZ.result("yaw, Vector3d.rotateZ", count, "1e-9 mm/s2"));
        out.add(quaternion.result("yaw, Quaterniond", count, "1e-9 mm/s2"));
        return out;
    }

    /** Counts results whose bits differ (a result of several numbers differs if any does) and the largest gap. */
    private static final class Tally {
        private int differing;
        private int notANumber;
        private double largest;

        void add(double... handThenJoml) {
            boolean differs = false;
            boolean nan = false;
            for (int k = 0; k < handThenJoml.length; k += 2) {
                double hand = handThenJoml[k];
                double joml = handThenJoml[k + 1];
                if (Double.doubleToLongBits(hand) != Double.doubleToLongBits(joml)) {
                    differs = true;
                    if (Double.isNaN(joml)) {
                        nan = true;
                    } else {
                        largest = Math.max(largest, Math.abs(hand - joml));
                    }
                }
            }
            differing += differs ? 1 : 0;
            notANumber += nan ? 1 : 0;
        }

        Comparison result(String what, int count, String unit) {
            return new Comparison(what, differing, notANumber, count, largest * 1e9, unit);
        }
    }
}
