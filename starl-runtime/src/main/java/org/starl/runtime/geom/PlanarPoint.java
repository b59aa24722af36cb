package org.starl.runtime.geom;

/** A point of the plane in millimetres: a corner of a polygon. */
public record PlanarPoint(double x, double y) {
}
