package org.starl.sim.view;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.geom.Point2D;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;

/** Fitting, panning and zooming map the world onto the screen and back. */
class ViewportTest {
    @Test
    void fitsTheWorldWithYUpAndZoomsAboutTheMouse() {
        Viewport view = new Viewport();
        view.fitOnce(new ItemPosition(0, 0, 0), new ItemPosition(5000, 3000, 0), 1060, 660);
        assertThat(view.scale()).isCloseTo(0.2, within(1e-9));
        Point2D.Double origin = view.toScreen(0, 0);
        Point2D.Double corner = view.toScreen(5000, 3000);
        assertThat(origin.y).as("y grows upwards").isGreaterThan(corner.y);
        assertThat(origin.x).isCloseTo(30, within(1e-9));

        Point2D.Double before = view.toWorld(400, 300);
        view.zoom(2, 400, 300);
        Point2D.Double after = view.toWorld(400, 300);
        assertThat(after.x).isCloseTo(before.x, within(1e-6));
        assertThat(after.y).isCloseTo(before.y, within(1e-6));
        assertThat(view.scale()).isCloseTo(0.4, within(1e-9));

        view.pan(10, -20);
        Point2D.Double moved = view.toScreen(after.x, after.y);
        assertThat(moved.x).isCloseTo(410, within(1e-6));
        assertThat(moved.y).isCloseTo(280, within(1e-6));
    }
}
