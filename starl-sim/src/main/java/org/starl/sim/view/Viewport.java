package org.starl.sim.view;

import java.awt.geom.AffineTransform;
import java.awt.geom.Point2D;
import org.starl.runtime.geom.ItemPosition;

/**
 * Maps the world (mm, y up) onto the screen (pixels, y down): fitted to the world's bounds,
 * then panned and zoomed by the user.
 */
final class Viewport {
    private static final double MARGIN_PX = 30;
    private double scale = 0.1;
    private double offsetX;
    private double offsetY;
    private boolean fitted;

    /** Fits the bounds into {@code width × height} the first time, or again after {@link #refit()}. */
    void fitOnce(ItemPosition min, ItemPosition max, int width, int height) {
        if (fitted || width <= 0 || height <= 0) {
            return;
        }
        double w = Math.max(1, max.x() - min.x());
        double h = Math.max(1, max.y() - min.y());
        scale = Math.min((width - 2 * MARGIN_PX) / w, (height - 2 * MARGIN_PX) / h);
        offsetX = (width - w * scale) / 2 - min.x() * scale;
        offsetY = (height + h * scale) / 2 + min.y() * scale;
        fitted = true;
    }

    void refit() {
        fitted = false;
    }

    AffineTransform transform() {
        AffineTransform t = new AffineTransform();
        t.translate(offsetX, offsetY);
        t.scale(scale, -scale);
        return t;
    }

    double scale() {
        return scale;
    }

    Point2D.Double toScreen(double x, double y) {
        return new Point2D.Double(offsetX + x * scale, offsetY - y * scale);
    }

    Point2D.Double toWorld(double px, double py) {
        return new Point2D.Double((px - offsetX) / scale, (offsetY - py) / scale);
    }

    void pan(double dxPx, double dyPx) {
        offsetX += dxPx;
        offsetY += dyPx;
    }

    /** Zooms by {@code factor} keeping the world point under ({@code px}, {@code py}) in place. */
    void zoom(double factor, double px, double py) {
        Point2D.Double anchor = toWorld(px, py);
        scale = Math.max(1e-4, Math.min(100, scale * factor));
        offsetX = px - anchor.x * scale;
        offsetY = py + anchor.y * scale;
    }
}
