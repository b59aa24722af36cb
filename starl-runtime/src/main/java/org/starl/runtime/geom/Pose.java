package org.starl.runtime.geom;

/** Where a robot is and which way it faces: position in millimetres, yaw in radians counter-clockwise from +x. */
public record Pose(ItemPosition position, double yawRad) {

    /** A pose at {@code (x, y, z)} facing {@code yawRad}. */
    public static Pose of(double x, double y, double z, double yawRad) {
        return new Pose(new ItemPosition(x, y, z), yawRad);
    }
}
