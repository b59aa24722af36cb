package org.starl.sim.view;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Point2D;
import java.util.function.IntConsumer;
import javax.swing.JComponent;

/** The world drawn to scale; drag to pan, wheel to zoom, double-click to fit, click a robot to select it. */
final class WorldView extends JComponent {
    private static final long serialVersionUID = 1L;
    private final transient Viewport viewport = new Viewport();
    private transient Snapshot snapshot;
    private int selected = -1;
    private transient IntConsumer onSelect = id -> { };

    WorldView(Snapshot first) {
        this.snapshot = first;
        setPreferredSize(new Dimension(900, 600));
        MouseAdapter mouse = new MouseAdapter() {
            private Point2D.Double last;

            @Override
            public void mousePressed(MouseEvent e) {
                last = new Point2D.Double(e.getX(), e.getY());
            }

            @Override
            public void mouseDragged(MouseEvent e) {
                viewport.pan(e.getX() - last.x, e.getY() - last.y);
                last = new Point2D.Double(e.getX(), e.getY());
                repaint();
            }

            @Override
            public void mouseWheelMoved(MouseWheelEvent e) {
                viewport.zoom(Math.pow(1.15, -e.getPreciseWheelRotation()), e.getX(), e.getY());
                repaint();
            }

            @Override
            public void mouseClicked(MouseEvent e) {
                if (e.getClickCount() == 2) {
                    viewport.refit();
                } else {
                    select(robotAt(e.getX(), e.getY()));
                }
                repaint();
            }
        };
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
    }

    void onSelect(IntConsumer listener) {
        onSelect = listener;
    }

    void show(Snapshot next) {
        snapshot = next;
        repaint();
    }

    int selected() {
        return selected;
    }

    void select(int id) {
        selected = id;
        onSelect.accept(id);
    }

    /** The robot drawn under the pixel, or -1. */
    int robotAt(int px, int py) {
        Point2D.Double w = viewport.toWorld(px, py);
        // Tiny robots are drawn at least 4 px wide; the click target follows the drawing.
        double slack = 6 / viewport.scale();
        for (Snapshot.Robot robot : snapshot.robots()) {
            if (Math.hypot(robot.x() - w.x, robot.y() - w.y) <= robot.radiusMm() + slack) {
                return robot.id();
            }
        }
        return -1;
    }

    /** Where robot {@code id} is drawn, for tests that click it. */
    Point2D.Double screenPosition(int id) {
        for (Snapshot.Robot robot : snapshot.robots()) {
            if (robot.id() == id) {
                return viewport.toScreen(robot.x(), robot.y());
            }
        }
        return null;
    }

    @Override
    protected void paintComponent(Graphics g) {
        viewport.fitOnce(snapshot.worldMin(), snapshot.worldMax(), getWidth(), getHeight());
        WorldPainter.paint((Graphics2D) g, snapshot, viewport, getWidth(), getHeight(), selected);
    }
}
