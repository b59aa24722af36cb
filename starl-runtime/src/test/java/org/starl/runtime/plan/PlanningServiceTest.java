package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.Pose;
import org.starl.runtime.random.RandomSource;
import org.starl.runtime.testplants.Unicycle;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.time.WallClock;

class PlanningServiceTest {
    private static PlanRequest wallLeg() {
        Unicycle unicycle = new Unicycle();
        return new PlanRequest(unicycle, unicycle.defaults(), RrtPlannerTest.WORLD, new Pose(RrtPlannerTest.A, 0),
                RrtPlannerTest.B, RrtPlannerTest.WALL, PlannerSettings.DEFAULT);
    }

    @Test
    void onARobotThePlanRunsOffTheClockThreadAndItsResultArrivesOnIt() throws Exception {
        AtomicReference<String> deliveredOn = new AtomicReference<>();
        CompletableFuture<PlanResult> result = new CompletableFuture<>();
        try (WallClock clock = new WallClock("planning-test-robot", e -> { });
             ThreadedPlanning planning = new ThreadedPlanning(clock, RandomSource.seeded(1), "planning-test-planner")) {
            planning.submit(wallLeg(), plan -> {
                deliveredOn.set(Thread.currentThread().getName());
                result.complete(plan);
            });
            assertThat(result.get(10, TimeUnit.SECONDS)).isInstanceOf(PlanResult.Found.class);
        }
        assertThat(deliveredOn.get()).isEqualTo("planning-test-robot");
    }

    @Test
    void aCancelledPlanIsNeverDelivered() throws Exception {
        CountDownLatch later = new CountDownLatch(1);
        AtomicReference<PlanResult> first = new AtomicReference<>();
        try (WallClock clock = new WallClock("planning-test-robot", e -> { });
             ThreadedPlanning planning = new ThreadedPlanning(clock, RandomSource.seeded(2), "planning-test-planner")) {
            // A robot submits and cancels on its clock's thread, where results are delivered too: a
            // plan found between the two (the taut path takes under a millisecond) must wait for both.
            clock.execute(() -> {
                PlanningService.Ticket ticket = planning.submit(wallLeg(), first::set);
                ticket.cancel();
                planning.submit(wallLeg(), plan -> later.countDown());
            });
            assertThat(later.await(10, TimeUnit.SECONDS)).isTrue();
        }
        assertThat(first.get()).isNull();
    }

    @Test
    void inSimulationTheResultArrivesAfterTheModelledDelay() {
        ManualClock clock = new ManualClock();
        AtomicReference<PlanResult> result = new AtomicReference<>();
        DeferredPlanning planning = new DeferredPlanning(clock, RandomSource.seeded(3), 20_000, 10);
        planning.submit(wallLeg(), result::set);
        clock.advanceBy(19_999);
        assertThat(result.get()).isNull();
        clock.advanceBy(1 + 10L * 10_000);
        assertThat(result.get()).isInstanceOf(PlanResult.Found.class);
        long expectedDelay = 20_000 + 10L * result.get().nodes();
        ManualClock again = new ManualClock();
        AtomicReference<Long> at = new AtomicReference<>();
        new DeferredPlanning(again, RandomSource.seeded(3), 20_000, 10).submit(wallLeg(), plan -> at.set(again.nowMicros()));
        again.advanceBy(1_000_000);
        assertThat(at.get()).isEqualTo(expectedDelay);
    }
}
