package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.Clearance;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.geom.Workspace;

class CornerGraphTest {
    private static final double CLEARANCE_MM = 200;
    private static final Workspace ROOM = new Workspace(ItemPosition.ORIGIN, new ItemPosition(6000, 4000, 3000), 2);
    /** A wall across the middle of the room, with a way round at either end. */
    private static final Obstacles WALL = new Obstacles(List.of(
            new BoxObstacle(new ItemPosition(2800, 1000, 0), new ItemPosition(3200, 3000, 3000))));
    private static final double[] FLOOR = {0};

    /** A search's points: {@code start}, {@code corners}, {@code goal}. */
    private static List<ItemPosition> between(ItemPosition start, List<ItemPosition> corners, ItemPosition goal) {
        List<ItemPosition> nodes = new ArrayList<>();
        nodes.add(start);
        nodes.addAll(corners);
        nodes.add(goal);
        return nodes;
    }

    @Test
    void theCandidatesAreThoseThatKeepTheClearanceInsideTheWorldAndEverySegmentIsTestedAhead() {
        CornerGraph graph = CornerGraph.around(WALL, ROOM, CLEARANCE_MM, FLOOR);
        List<ItemPosition> expected = new ArrayList<>();
        for (ItemPosition candidate : CornerCandidates.around(WALL, CLEARANCE_MM, FLOOR)) {
            if (ROOM.contains(candidate) && ROOM.distance(candidate, WALL) >= CLEARANCE_MM) {
                expected.add(candidate);
            }
        }
        assertThat(graph.points()).containsExactlyElementsOf(expected).hasSize(20);
        assertThat(graph.testedAhead()).isTrue();
        int blocked = 0;
        for (int i = 0; i < graph.size(); i++) {
            for (int j = 0; j < graph.size(); j++) {
                ItemPosition a = graph.points().get(i);
                ItemPosition b = graph.points().get(j);
                assertThat(graph.lengthMm(i, j)).isEqualTo(ROOM.distance(a, b));
                if (i != j) {
                    boolean clear = Clearance.segmentClear(a, b, WALL, 2, CLEARANCE_MM);
                    assertThat(graph.clear(i, j)).as("%s - %s", a, b).isEqualTo(clear);
                    blocked += clear ? 0 : 1;
                }
            }
        }
        // Candidates on opposite faces of the wall cannot see each other.
        assertThat(blocked).isPositive();
    }

    @Test
    void aPlanThatKeepsClearOfTheWorldsSidesPassesNoCornerTooNearThem() {
        // The wall's left end is 300 mm from the world's side: its corners there are 100 mm from it.
        Obstacles nearTheSide = new Obstacles(List.of(
                new BoxObstacle(new ItemPosition(300, 1000, 0), new ItemPosition(700, 3000, 3000))));
        CornerGraph graph = CornerGraph.around(nearTheSide, ROOM, CLEARANCE_MM, FLOOR);
        boolean[] keeping = graph.keeping(ROOM, 150);
        List<ItemPosition> kept = new ArrayList<>();
        for (int i = 0; i < graph.size(); i++) {
            assertThat(keeping[i]).isEqualTo(ROOM.sideClearanceMm(graph.points().get(i)) >= 150);
            if (keeping[i]) {
                kept.add(graph.points().get(i));
            }
        }
        assertThat(kept).isNotEmpty().hasSizeLessThan(graph.size());
        // From below the wall to above it: round its right end, as a search without those corners goes.
        ItemPosition start = ItemPosition.of(500, 500);
        ItemPosition goal = ItemPosition.of(500, 3500);
        List<ItemPosition> nodes = between(start, graph.points(), goal);
        List<ItemPosition> without = between(start, kept, goal);
        LazyShortestPath.SegmentTest clear = new ClearSegments(nearTheSide, 2, CLEARANCE_MM);
        List<ItemPosition> expected = LazyShortestPath.find(without, ROOM, clear, without.size() * without.size());
        assertThat(expected).isNotNull();
        assertThat(LazyShortestPath.find(nodes, 1, graph, keeping, ROOM, clear, nodes.size() * nodes.size()))
                .containsExactlyElementsOf(expected)
                .allSatisfy(p -> assertThat(ROOM.sideClearanceMm(p)).isGreaterThanOrEqualTo(150));
    }

    @Test
    void aMapWithMoreCandidatesThanTheLimitKeepsThemUntested() {
        List<org.starl.runtime.geom.Obstacle> boxes = new ArrayList<>();
        for (int k = 0; k < 4; k++) {
            boxes.add(new BoxObstacle(new ItemPosition(500 + 1300 * k, 1000, 0), new ItemPosition(800 + 1300 * k, 1300, 3000)));
        }
        CornerGraph graph = CornerGraph.around(new Obstacles(boxes), ROOM, CLEARANCE_MM, FLOOR);
        assertThat(graph.size()).isGreaterThan(CornerGraph.TESTED_AHEAD_LIMIT);
        assertThat(graph.testedAhead()).isFalse();
    }

    @Test
    void theShortestPathOverAGraphIsTheOneFoundWithoutItAndTestsOnlyTheSegmentsToTheEnds() {
        CornerGraph graph = CornerGraph.around(WALL, ROOM, CLEARANCE_MM, FLOOR);
        ItemPosition start = ItemPosition.of(1000, 2000);
        ItemPosition goal = ItemPosition.of(5000, 2100);
        List<ItemPosition> nodes = between(start, graph.points(), goal);
        AtomicInteger untold = new AtomicInteger();
        AtomicInteger told = new AtomicInteger();
        LazyShortestPath.SegmentTest clear = new ClearSegments(WALL, 2, CLEARANCE_MM);
        int budget = nodes.size() * nodes.size();
        List<ItemPosition> alone = LazyShortestPath.find(nodes, ROOM, (a, b) -> {
            untold.incrementAndGet();
            return clear.allows(a, b);
        }, budget);
        List<ItemPosition> withGraph = LazyShortestPath.find(nodes, 1, graph, null, ROOM, (a, b) -> {
            told.incrementAndGet();
            assertThat(a == start || b == start || a == goal || b == goal).as("tested %s - %s", a, b).isTrue();
            return clear.allows(a, b);
        }, budget);
        assertThat(alone).isNotNull().hasSizeGreaterThan(2);
        assertThat(withGraph).containsExactlyElementsOf(alone);
        assertThat(told.get()).isLessThan(untold.get());
    }

    @Test
    void plansAgainstTheSameMapShareOneGraphAndADifferentClearanceHasItsOwn() {
        CornerGraphs graphs = new CornerGraphs();
        CornerGraph first = graphs.around(WALL, ROOM, CLEARANCE_MM, FLOOR);
        Obstacles sameWall = new Obstacles(new ArrayList<>(WALL.items()));
        assertThat(graphs.around(sameWall, ROOM, CLEARANCE_MM, new double[] {0})).isSameAs(first);
        assertThat(graphs.around(WALL, ROOM, CLEARANCE_MM + 50, FLOOR)).isNotSameAs(first);
        assertThat(graphs.around(WALL, ROOM, CLEARANCE_MM, new double[] {0, 1000})).isNotSameAs(first);
    }

    @Test
    void onlyTheMostRecentlyUsedGraphsAreKept() {
        CornerGraphs graphs = new CornerGraphs();
        CornerGraph first = graphs.around(WALL, ROOM, CLEARANCE_MM, FLOOR);
        for (int k = 1; k <= CornerGraphs.KEPT; k++) {
            graphs.around(WALL, ROOM, CLEARANCE_MM + k, FLOOR);
        }
        CornerGraph again = graphs.around(WALL, ROOM, CLEARANCE_MM, FLOOR);
        assertThat(again).isNotSameAs(first);
        assertThat(again.points()).containsExactlyElementsOf(first.points());
    }
}
