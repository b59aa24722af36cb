package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Workspace;

class LazyShortestPathTest {
    private static final Workspace PLANE = new Workspace(ItemPosition.ORIGIN, new ItemPosition(10_000, 10_000, 0), 2);
    private static final ItemPosition START = ItemPosition.of(0, 0);
    private static final ItemPosition GOAL = ItemPosition.of(1000, 0);
    private static final ItemPosition ABOVE = ItemPosition.of(500, 100);
    private static final ItemPosition FAR_ABOVE = ItemPosition.of(500, 1000);

    @Test
    void anAllowedStraightSegmentIsTheWholePathAndTheOnlyOneTested() {
        AtomicInteger tests = new AtomicInteger();
        List<ItemPosition> path = LazyShortestPath.find(List.of(START, ABOVE, FAR_ABOVE, GOAL), PLANE, (a, b) -> {
            tests.incrementAndGet();
            return true;
        }, 10);
        assertThat(path).containsExactly(START, GOAL);
        assertThat(tests).hasValue(1);
    }

    @Test
    void aForbiddenSegmentIsRoutedAroundByTheShortestDetour() {
        LazyShortestPath.SegmentTest notStraight = (a, b) -> !(a.y() == 0 && b.y() == 0);
        List<ItemPosition> path = LazyShortestPath.find(List.of(START, FAR_ABOVE, ABOVE, GOAL), PLANE, notStraight, 10);
        assertThat(path).containsExactly(START, ABOVE, GOAL);
    }

    @Test
    void noAllowedPathIsNull() {
        assertThat(LazyShortestPath.find(List.of(START, ABOVE, GOAL), PLANE, (a, b) -> false, 10)).isNull();
    }

    @Test
    void aTargetTheTestDoesNotAdmitHasNoPathAndNoSegmentIsTested() {
        AtomicInteger tests = new AtomicInteger();
        LazyShortestPath.SegmentTest goalCrowded = new LazyShortestPath.SegmentTest() {
            @Override
            public boolean allows(ItemPosition from, ItemPosition to) {
                tests.incrementAndGet();
                return !from.equals(GOAL) && !to.equals(GOAL);
            }

            @Override
            public boolean admits(ItemPosition point) {
                return !point.equals(GOAL);
            }
        };
        assertThat(LazyShortestPath.find(List.of(START, ABOVE, FAR_ABOVE, GOAL), PLANE, goalCrowded, 100)).isNull();
        assertThat(tests).hasValue(0);
    }

    @Test
    void aPointTheTestDoesNotAdmitIsRoutedAroundWithoutTestingItsSegments() {
        List<List<ItemPosition>> tested = new ArrayList<>();
        LazyShortestPath.SegmentTest notStraightNorLow = new LazyShortestPath.SegmentTest() {
            @Override
            public boolean allows(ItemPosition from, ItemPosition to) {
                tested.add(List.of(from, to));
                return !(from.y() == 0 && to.y() == 0);
            }

            @Override
            public boolean admits(ItemPosition point) {
                return !point.equals(ABOVE);
            }
        };
        List<ItemPosition> path = LazyShortestPath.find(List.of(START, ABOVE, FAR_ABOVE, GOAL), PLANE,
                notStraightNorLow, 10);
        assertThat(path).containsExactly(START, FAR_ABOVE, GOAL);
        assertThat(tested).noneMatch(segment -> segment.contains(ABOVE));
    }

    @Test
    void everyUntestedSegmentOfACandidatePathIsTestedEvenAfterOneFails() {
        List<List<ItemPosition>> tested = new ArrayList<>();
        LazyShortestPath.SegmentTest onlyAboveToGoal = (a, b) -> {
            tested.add(List.of(a, b));
            return a.equals(ABOVE) && b.equals(GOAL);
        };
        assertThat(LazyShortestPath.find(List.of(START, ABOVE, GOAL), PLANE, onlyAboveToGoal, 10)).isNull();
        // The second candidate, START-ABOVE-GOAL, fails at its first segment; its second is tested too.
        assertThat(tested).containsExactly(List.of(START, GOAL), List.of(START, ABOVE), List.of(ABOVE, GOAL));
    }

    @Test
    void theSearchStopsAfterItsBudget() {
        // Only the detour over FAR_ABOVE is allowed, and it is the third path tried.
        LazyShortestPath.SegmentTest onlyHigh = (a, b) -> a.equals(FAR_ABOVE) || b.equals(FAR_ABOVE);
        List<ItemPosition> points = List.of(START, ABOVE, FAR_ABOVE, GOAL);
        assertThat(LazyShortestPath.find(points, PLANE, onlyHigh, 2)).isNull();
        assertThat(LazyShortestPath.find(points, PLANE, onlyHigh, 3)).containsExactly(START, FAR_ABOVE, GOAL);
    }
}
