package org.starl.runtime.avoid;

import org.starl.runtime.geom.PlanarLengths;

/**
 * Another robot as this robot senses it: where its centre is, how fast it moves, how large it is.
 *
 * @param id       the other robot's id
 * @param xMm      its centre, mm
 * @param yMm      its centre, mm
 * @param zMm      its centre, mm (0 for a ground robot)
 * @param vxMmPerS its velocity, mm/s
 * @param vyMmPerS its velocity, mm/s
 * @param radiusMm the radius of its body, mm
 */
public record Neighbour(int id, double xMm, double yMm, double zMm, double vxMmPerS, double vyMmPerS,
                        double radiusMm) {

    /** Its speed in the plane, mm/s. */
    public double planarSpeedMmPerS() {
        return PlanarLengths.length(vxMmPerS, vyMmPerS);
    }
}
