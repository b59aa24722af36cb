package org.starl.runtime.position;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.assertj.core.data.Offset;
import org.junit.jupiter.api.Test;
import org.starl.runtime.avoid.SensedRobots;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.time.ManualClock;

class FeedNeighboursTest {
    private final ManualClock clock = new ManualClock();

    private FeedNeighbours feed() {
        Map<String, Integer> team = new LinkedHashMap<>();
        team.put("create0", 0);
        team.put("create1", 1);
        FixPlausibility robots = new FixPlausibility(1000, 50, 500_000);
        return new FeedNeighbours(team, 165, 500_000, clock, robots, robots.forOtherBodies());
    }

    /** One body sensed, as these tests read it. */
    private record Body(int id, double xMm, double vxMmPerS, double radiusMm, double planarSpeedMmPerS) {
    }

    private static List<Body> near(FeedNeighbours feed, double x, double y, double range) {
        SensedRobots sensed = new SensedRobots();
        feed.senseNear(x, y, range, sensed);
        List<Body> found = new ArrayList<>();
        for (int k = 0; k < sensed.size(); k++) {
            found.add(new Body(sensed.id(k), sensed.xMm(k), sensed.vxMmPerS(k), sensed.radiusMm(k),
                    sensed.planarSpeedMmPerS(k)));
        }
        return found;
    }

    @Test
    void teamBodiesTakeTheirIdsOthersMinusOneAndVelocityComesFromSuccessiveFixes() {
        FeedNeighbours feed = feed();
        for (int i = 0; i <= 20; i++) {
            feed.fixed(new PositionFix("create1", new ItemPosition(1000 + 20 * i, 500, 0), 0));
            feed.fixed(new PositionFix("trolley", new ItemPosition(3000, 500, 0), 0));
            clock.advanceBy(50_000);
        }
        List<Body> found = near(feed, 1000, 500, 5000);
        assertThat(found).extracting(Body::id).containsExactly(1, -1);
        Body create = found.get(0);
        assertThat(create.xMm()).isEqualTo(1400);
        // 20 mm every 50 ms: 400 mm/s.
        assertThat(create.vxMmPerS()).isCloseTo(400, Offset.offset(5.0));
        assertThat(create.radiusMm()).isEqualTo(165);
        assertThat(found.get(1).planarSpeedMmPerS()).isZero();
        assertThat(near(feed, 1000, 500, 1000)).extracting(Body::id).containsExactly(1);
    }

    @Test
    void aBodyWhoseLastFixIsStaleIsForgotten() {
        FeedNeighbours feed = feed();
        feed.fixed(new PositionFix("create1", new ItemPosition(1000, 500, 0), 0));
        clock.advanceBy(400_000);
        assertThat(near(feed, 1000, 500, 100)).hasSize(1);
        clock.advanceBy(200_000);
        assertThat(near(feed, 1000, 500, 100)).isEmpty();
    }

    @Test
    void aFeedNamingTooManyBodiesIsCappedAndCounted() {
        FeedNeighbours feed = feed();
        for (int i = 0; i < FeedNeighbours.MAX_BODIES + 10; i++) {
            feed.fixed(new PositionFix("body" + i, new ItemPosition(i, 0, 0), 0));
        }
        assertThat(near(feed, 0, 0, 1e9)).hasSize(FeedNeighbours.MAX_BODIES);
        assertThat(feed.ignoredBodies()).isEqualTo(10);
    }

    @Test
    void aTeamRobotCannotJumpButAfterALongGapItsNextFixIsBelieved() {
        FeedNeighbours feed = feed();
        feed.fixed(new PositionFix("create1", new ItemPosition(1000, 500, 0), 0));
        clock.advanceBy(50_000);
        // 1000 mm/s for 50 ms, plus 50 mm: 100 mm is the most it can have moved.
        feed.fixed(new PositionFix("create1", new ItemPosition(1101, 500, 0), 0));
        assertThat(near(feed, 1000, 500, 10)).extracting(Body::xMm).containsExactly(1000.0);
        feed.fixed(new PositionFix("create1", new ItemPosition(1099, 500, 0), 0));
        assertThat(near(feed, 1000, 500, 200)).extracting(Body::xMm).containsExactly(1099.0);
        assertThat(feed.implausible()).isEqualTo(1);
        clock.advanceBy(600_000);
        feed.fixed(new PositionFix("create1", new ItemPosition(3000, 2000, 0), 0));
        List<Body> found = near(feed, 3000, 2000, 10);
        assertThat(found).hasSize(1);
        assertThat(found.get(0).planarSpeedMmPerS()).as("no speed from a fix after a gap").isZero();
        assertThat(feed.implausible()).isEqualTo(1);
    }

    @Test
    void anotherBodyMayMoveFasterThanARobotButNotTeleport() {
        FeedNeighbours feed = feed();
        feed.fixed(new PositionFix("person", new ItemPosition(1000, 500, 0), 0));
        clock.advanceBy(100_000);
        // 2 m/s: too fast for a team robot (1000 mm/s), not for a person (3000 mm/s).
        feed.fixed(new PositionFix("person", new ItemPosition(1200, 500, 0), 0));
        feed.fixed(new PositionFix("create1", new ItemPosition(1000, 900, 0), 0));
        clock.advanceBy(100_000);
        feed.fixed(new PositionFix("create1", new ItemPosition(1200, 900, 0), 0));
        clock.advanceBy(20_000);
        feed.fixed(new PositionFix("person", new ItemPosition(4000, 500, 0), 0));
        assertThat(near(feed, 1000, 500, 1000)).extracting(Body::xMm).containsExactlyInAnyOrder(1200.0, 1000.0);
        assertThat(feed.implausible()).isEqualTo(2);
    }

    @Test
    void aNewBodyTakesThePlaceOfAStaleOneWhenTheFeedIsFullAndTeamRobotsAlwaysFit() {
        FeedNeighbours feed = feed();
        for (int i = 0; i < FeedNeighbours.MAX_BODIES; i++) {
            feed.fixed(new PositionFix("junk" + i, new ItemPosition(i, 0, 0), 0));
        }
        feed.fixed(new PositionFix("create1", new ItemPosition(2000, 2000, 0), 0));
        feed.fixed(new PositionFix("person", new ItemPosition(1000, 1000, 0), 0));
        assertThat(feed.ignoredBodies()).isEqualTo(1);
        assertThat(near(feed, 2000, 2000, 10)).extracting(Body::id).containsExactly(1);
        clock.advanceBy(600_000);
        feed.fixed(new PositionFix("person", new ItemPosition(1000, 1000, 0), 0));
        assertThat(near(feed, 1000, 1000, 10)).extracting(Body::id).containsExactly(-1);
        assertThat(feed.ignoredBodies()).isEqualTo(1);
    }
}
