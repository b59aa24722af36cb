package org.starl.sim.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.random.RandomSource;

/**
 * Places {@code count} robots by a scenario layout: {@code random} (uniform in free space,
 * at least 3 radii apart), {@code grid} (row by row from the world's min corner), {@code circle}
 * (evenly around the world's centre). A layout that cannot fit is an error, never an overlap.
 */
final class Layouts {
    private static final int RANDOM_TRIES_PER_ROBOT = 2_000;
    private static final long RANDOM_TRIES = 2_000_000;
    /** The densest packing of equal discs in the plane, π/(2√3): no layout of them covers more. */
    private static final double PACKING_DENSITY = Math.PI / (2 * Math.sqrt(3));

    private Layouts() {
    }

    /** Thrown with a message saying why the robots do not fit. */
    static final class DoesNotFit extends Exception {
        private static final long serialVersionUID = 1L;

        DoesNotFit(String message) {
            super(message);
        }
    }

    /** A placed robot's position and heading. */
    record Placement(ItemPosition position, double headingRad) {
    }

    /**
     * Draws positions uniformly until one is free and 3 radii from every robot placed (those of
     * {@code taken} and of this layout): each draw costs a look at the cells around it, not at
     * every robot. A count whose discs could not fit in the world even packed tightly is refused
     * before any draw; a layout that jams is refused after 2,000 failed draws for one robot, or
     * 2,000,000 draws in all.
     */
    static List<Placement> random(int count, double radiusMm, Scenario.Bounds world, Obstacles obstacles,
                                  Occupancy taken, RandomSource random) throws DoesNotFit {
        double spacingMm = 3 * radiusMm;
        // Centres lie in the world shrunk by a radius; discs of diameter 3 radii round them in it grown by 1.5.
        double widthMm = world.max().x() - world.min().x() + radiusMm;
        double depthMm = world.max().y() - world.min().y() + radiusMm;
        double mostThatFit = PACKING_DENSITY * widthMm * depthMm / (Math.PI * spacingMm * spacingMm / 4);
        if (count > mostThatFit) {
            throw new DoesNotFit(String.format(Locale.ROOT, "%,d robots do not fit at random at least 3 radii (%s mm) "
                    + "apart: the world's floor holds at most %,d however they are placed", count, spacingMm,
                    (long) mostThatFit));
        }
        List<Placement> placed = new ArrayList<>();
        Occupancy mine = new Occupancy(spacingMm);
        long tries = 0;
        for (int i = 0; i < count; i++) {
            ItemPosition found = null;
            for (int attempt = 0; attempt < RANDOM_TRIES_PER_ROBOT && tries < RANDOM_TRIES && found == null; attempt++) {
                tries++;
                ItemPosition candidate = ItemPosition.of(
                        random.nextDouble(world.min().x() + radiusMm, world.max().x() - radiusMm),
                        random.nextDouble(world.min().y() + radiusMm, world.max().y() - radiusMm));
                // The cheap look at the neighbours first: near a jam most draws fail it.
                if (mine.closerThan(candidate, spacingMm) == null && taken.closerThan(candidate, spacingMm) == null
                        && isFree(candidate, radiusMm, obstacles)) {
                    found = candidate;
                }
            }
            if (found == null) {
                throw new DoesNotFit("cannot place " + count + " robots at random at least 3 radii apart in the free "
                        + "space: only " + i + " fit");
            }
            mine.add(found);
            placed.add(new Placement(found, random.nextDouble(-Math.PI, Math.PI)));
        }
        return placed;
    }

    static List<Placement> grid(int count, double radiusMm, double spacingMm, Scenario.Bounds world, Obstacles obstacles)
            throws DoesNotFit {
        int columns = (int) Math.floor((world.max().x() - world.min().x() - 2 * radiusMm) / spacingMm) + 1;
        if (spacingMm < 2 * radiusMm) {
            throw new DoesNotFit("grid spacing " + spacingMm + " mm is less than a robot's diameter " + 2 * radiusMm + " mm");
        }
        List<Placement> placed = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            int row = i / columns;
            int column = i % columns;
            ItemPosition p = ItemPosition.of(world.min().x() + radiusMm + column * spacingMm,
                    world.min().y() + radiusMm + row * spacingMm);
            if (p.y() > world.max().y() - radiusMm) {
                throw new DoesNotFit("a grid of " + count + " robots " + spacingMm + " mm apart does not fit in the world: "
                        + "only " + i + " fit (" + columns + " to a row)");
            }
            if (!isFree(p, radiusMm, obstacles)) {
                throw new DoesNotFit("grid position " + i + " at " + p.format(0) + " overlaps an obstacle");
            }
            placed.add(new Placement(p, 0));
        }
        return placed;
    }

    static List<Placement> circle(int count, double radiusMm, double circleRadiusMm, Scenario.Bounds world,
                                  Obstacles obstacles) throws DoesNotFit {
        double cx = (world.min().x() + world.max().x()) / 2;
        double cy = (world.min().y() + world.max().y()) / 2;
        if (count > 1 && 2 * circleRadiusMm * Math.sin(Math.PI / count) < 2 * radiusMm) {
            throw new DoesNotFit(count + " robots do not fit on a circle of radius " + circleRadiusMm + " mm without "
                    + "overlapping");
        }
        List<Placement> placed = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            double angle = 2 * Math.PI * i / count;
            ItemPosition p = ItemPosition.of(cx + circleRadiusMm * Math.cos(angle), cy + circleRadiusMm * Math.sin(angle));
            if (p.x() < world.min().x() + radiusMm || p.x() > world.max().x() - radiusMm
                    || p.y() < world.min().y() + radiusMm || p.y() > world.max().y() - radiusMm) {
                throw new DoesNotFit("a circle of radius " + circleRadiusMm + " mm around the world's centre leaves the world");
            }
            if (!isFree(p, radiusMm, obstacles)) {
                throw new DoesNotFit("circle position " + i + " at " + p.format(0) + " overlaps an obstacle");
            }
            // Facing the centre.
            placed.add(new Placement(p, angle + Math.PI));
        }
        return placed;
    }

    private static boolean isFree(ItemPosition p, double radiusMm, Obstacles obstacles) {
        return obstacles.distanceMm(p, 2) > radiusMm;
    }
}
