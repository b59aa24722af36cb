package org.starl.sim.view;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.util.List;
import java.util.Locale;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.sim.plot.FlagColours;
import org.starl.sim.plot.RobotColours;
import org.starl.sim.plot.TracePlots;

/**
 * Draws a {@link Snapshot} with Java2D only (no Swing), so that the window, the tests and
 * the documentation's screenshots share one picture. Robots are drawn to scale: a ground robot
 * as a disc with a heading line, a quadrotor as four rotors with its altitude; the ring
 * around a robot is its flag colour; a robot in contact has a red-rimmed yellow burst behind it.
 */
final class WorldPainter {
    static final Color ACTIVE = FlagColours.ACTIVE;
    static final Color DONE = FlagColours.DONE;
    static final Color FAILED = FlagColours.FAILED;
    static final Color IDLE = FlagColours.IDLE;
    /** The rim of the contact burst: a red no robot, flag or obstacle is drawn in. */
    static final Color CONTACT = new Color(0xff3300);
    private static final Color CONTACT_FILL = new Color(255, 214, 0, 190);
    private static final int BURST_SPIKES = 12;
    private static final Color OBSTACLE = new Color(150, 150, 150);
    private static final Font LABEL = new Font(Font.SANS_SERIF, Font.PLAIN, 11);
    private static final Font CLOCK = new Font(Font.MONOSPACED, Font.BOLD, 14);
    private static final float[] DASH = {6f, 4f};

    private WorldPainter() {
    }

    static Color flagColour(Snapshot.Robot robot) {
        return robot.failed() ? FAILED : robot.done() ? DONE : robot.active() ? ACTIVE : IDLE;
    }

    static void paint(Graphics2D g, Snapshot s, Viewport view, int width, int height, int selected) {
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, width, height);
        world(g, s, view);
        for (Snapshot.Robot robot : s.robots()) {
            paths(g, robot, view);
        }
        // Every burst before any body, so that a mark never hides the robot it touched.
        for (Snapshot.Robot robot : s.robots()) {
            if (robot.contactWith() != null) {
                burst(g, view.toScreen(robot.x(), robot.y()), radiusPx(robot, view));
            }
        }
        for (Snapshot.Robot robot : s.robots()) {
            body(g, robot, view, robot.id() == selected);
        }
        clock(g, s);
        scaleBar(g, view, height);
    }

    private static void world(Graphics2D g, Snapshot s, Viewport view) {
        Shape bounds = view.transform().createTransformedShape(new Rectangle2D.Double(s.worldMin().x(),
                s.worldMin().y(), s.worldMax().x() - s.worldMin().x(), s.worldMax().y() - s.worldMin().y()));
        g.setColor(new Color(0xf6f6f0));
        g.fill(bounds);
        g.setColor(new Color(0xe4e4e4));
        g.setStroke(new BasicStroke(1f));
        for (double x = Math.ceil(s.worldMin().x() / 1000) * 1000; x <= s.worldMax().x(); x += 1000) {
            line(g, view, x, s.worldMin().y(), x, s.worldMax().y());
        }
        for (double y = Math.ceil(s.worldMin().y() / 1000) * 1000; y <= s.worldMax().y(); y += 1000) {
            line(g, view, s.worldMin().x(), y, s.worldMax().x(), y);
        }
        g.setColor(Color.DARK_GRAY);
        g.draw(bounds);
        for (Obstacle obstacle : s.obstacles().items()) {
            Shape shape = view.transform().createTransformedShape(TracePlots.outline(obstacle));
            g.setColor(OBSTACLE);
            g.fill(shape);
            g.setColor(Color.DARK_GRAY);
            g.draw(shape);
        }
        g.setFont(LABEL);
        for (int i = 0; i < s.waypoints().size(); i++) {
            ItemPosition w = s.waypoints().get(i);
            Point2D.Double p = view.toScreen(w.x(), w.y());
            Path2D.Double diamond = new Path2D.Double();
            diamond.moveTo(p.x, p.y - 6);
            diamond.lineTo(p.x + 6, p.y);
            diamond.lineTo(p.x, p.y + 6);
            diamond.lineTo(p.x - 6, p.y);
            diamond.closePath();
            g.setColor(Color.BLACK);
            g.draw(diamond);
            g.drawString("w" + i, (float) p.x + 8, (float) p.y - 6);
        }
    }

    private static void paths(Graphics2D g, Snapshot.Robot robot, Viewport view) {
        Color colour = RobotColours.of(robot.id());
        g.setColor(new Color(colour.getRed(), colour.getGreen(), colour.getBlue(), 140));
        g.setStroke(new BasicStroke(1.5f));
        polyline(g, view, robot.trail(), null);
        if (!robot.plan().isEmpty() && robot.active()) {
            g.setColor(colour);
            g.setStroke(new BasicStroke(1.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, DASH, 0f));
            polyline(g, view, robot.plan(), new ItemPosition(robot.x(), robot.y(), robot.z()));
        }
        if (robot.target() != null) {
            Point2D.Double t = view.toScreen(robot.target().x(), robot.target().y());
            g.setColor(colour);
            g.setStroke(new BasicStroke(2f));
            g.draw(new Line2D.Double(t.x - 7, t.y - 7, t.x + 7, t.y + 7));
            g.draw(new Line2D.Double(t.x - 7, t.y + 7, t.x + 7, t.y - 7));
        }
    }

    private static void body(Graphics2D g, Snapshot.Robot robot, Viewport view, boolean selected) {
        Color colour = RobotColours.of(robot.id());
        Point2D.Double c = view.toScreen(robot.x(), robot.y());
        double r = radiusPx(robot, view);
        double hx = Math.cos(robot.yaw());
        double hy = -Math.sin(robot.yaw());
        if (robot.aerial()) {
            g.setStroke(new BasicStroke(2f));
            for (int k = 0; k < 4; k++) {
                double a = robot.yaw() + Math.PI / 4 + k * Math.PI / 2;
                double rx = c.x + Math.cos(a) * r * 0.7;
                double ry = c.y - Math.sin(a) * r * 0.7;
                g.setColor(Color.DARK_GRAY);
                g.draw(new Line2D.Double(c.x, c.y, rx, ry));
                Ellipse2D rotor = new Ellipse2D.Double(rx - r * 0.35, ry - r * 0.35, r * 0.7, r * 0.7);
                g.setColor(colour);
                g.fill(rotor);
                g.setColor(flagColour(robot));
                g.draw(rotor);
            }
            g.setColor(Color.BLACK);
            g.draw(new Line2D.Double(c.x, c.y, c.x + hx * r, c.y + hy * r));
        } else {
            Ellipse2D disc = new Ellipse2D.Double(c.x - r, c.y - r, 2 * r, 2 * r);
            g.setColor(colour);
            g.fill(disc);
            g.setColor(flagColour(robot));
            g.setStroke(new BasicStroke(3f));
            g.draw(disc);
            g.setColor(Color.WHITE);
            g.setStroke(new BasicStroke(2f));
            g.draw(new Line2D.Double(c.x, c.y, c.x + hx * r, c.y + hy * r));
        }
        if (selected) {
            g.setColor(Color.BLACK);
            g.setStroke(new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, DASH, 0f));
            g.draw(new Ellipse2D.Double(c.x - r - 6, c.y - r - 6, 2 * r + 12, 2 * r + 12));
        }
        g.setFont(LABEL);
        g.setColor(Color.BLACK);
        String label = String.valueOf(robot.id());
        if (robot.aerial()) {
            label += String.format(Locale.ROOT, "  z %.2f m", robot.z() / 1000);
        }
        if (!robot.radioOn()) {
            label += "  radio off";
        }
        if (robot.contactWith() != null) {
            label += "  contact: " + robot.contactWith();
        }
        g.drawString(label, (float) (c.x + r + 4), (float) (c.y - r));
        if (robot.crashed()) {
            g.setColor(Color.BLACK);
            g.setStroke(new BasicStroke(3f));
            g.draw(new Line2D.Double(c.x - r, c.y - r, c.x + r, c.y + r));
            g.draw(new Line2D.Double(c.x - r, c.y + r, c.x + r, c.y - r));
        }
    }

    /** Never smaller than a few pixels, so that a zoomed-out crowd stays visible. */
    private static double radiusPx(Snapshot.Robot robot, Viewport view) {
        return Math.max(4, robot.radiusMm() * view.scale());
    }

    /** A star of spikes round a robot of radius {@code r} pixels: it stands out at any zoom. */
    private static void burst(Graphics2D g, Point2D.Double c, double r) {
        double inner = r + 3;
        double outer = r + Math.max(9, r * 0.55);
        Path2D.Double star = new Path2D.Double();
        for (int k = 0; k < 2 * BURST_SPIKES; k++) {
            double a = Math.PI * k / BURST_SPIKES;
            double radius = k % 2 == 0 ? outer : inner;
            double px = c.x + Math.cos(a) * radius;
            double py = c.y - Math.sin(a) * radius;
            if (k == 0) {
                star.moveTo(px, py);
            } else {
                star.lineTo(px, py);
            }
        }
        star.closePath();
        g.setColor(CONTACT_FILL);
        g.fill(star);
        g.setColor(CONTACT);
        g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(star);
    }

    private static void clock(Graphics2D g, Snapshot s) {
        g.setFont(CLOCK);
        String text = String.format(Locale.ROOT, "%s  t = %.2f s  %s", s.scenario(), s.tS(), s.status());
        g.setColor(new Color(255, 255, 255, 200));
        g.fillRect(4, 4, g.getFontMetrics().stringWidth(text) + 12, 22);
        g.setColor(Color.BLACK);
        g.drawString(text, 10, 20);
    }

    private static void scaleBar(Graphics2D g, Viewport view, int height) {
        double metre = 1000 * view.scale();
        double length = metre;
        String label = "1 m";
        if (metre < 40) {
            length = metre * 10;
            label = "10 m";
        } else if (metre > 400) {
            length = metre / 10;
            label = "10 cm";
        }
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(2f));
        g.draw(new Line2D.Double(10, height - 12, 10 + length, height - 12));
        g.setFont(LABEL);
        g.drawString(label, 14, height - 16);
    }

    private static void line(Graphics2D g, Viewport view, double x0, double y0, double x1, double y1) {
        Point2D.Double a = view.toScreen(x0, y0);
        Point2D.Double b = view.toScreen(x1, y1);
        g.draw(new Line2D.Double(a, b));
    }

    private static void polyline(Graphics2D g, Viewport view, List<ItemPosition> points, ItemPosition from) {
        Path2D.Double path = new Path2D.Double();
        boolean first = true;
        if (from != null) {
            Point2D.Double p = view.toScreen(from.x(), from.y());
            path.moveTo(p.x, p.y);
            first = false;
        }
        for (ItemPosition point : points) {
            Point2D.Double p = view.toScreen(point.x(), point.y());
            if (first) {
                path.moveTo(p.x, p.y);
                first = false;
            } else {
                path.lineTo(p.x, p.y);
            }
        }
        if (!first) {
            g.draw(path);
        }
    }
}
