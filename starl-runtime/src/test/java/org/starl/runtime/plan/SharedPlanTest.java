package org.starl.runtime.plan;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Queue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;
import org.junit.jupiter.api.Test;

class SharedPlanTest {
    /** Planning threads that never get round to anything: what is handed to them waits here. */
    private final Queue<Runnable> queued = new ArrayDeque<>();
    private final List<String> computed = Collections.synchronizedList(new ArrayList<>());

    private Supplier<PlanResult> plan(String name) {
        return () -> {
            computed.add(name);
            return new PlanResult.GaveUp(name, name.length());
        };
    }

    @Test
    void aPlanNoThreadHasBegunIsComputedByTheThreadThatNeedsItAndOnlyOnce() {
        SharedPlan plan = SharedPlan.first().then(plan("a"), queued::add);

        assertThat(queued).hasSize(1);
        assertThat(plan.result()).isEqualTo(new PlanResult.GaveUp("a", 1));
        queued.poll().run();

        assertThat(computed).containsExactly("a");
        assertThat(plan.result()).isEqualTo(new PlanResult.GaveUp("a", 1));
    }

    @Test
    void aRobotsPlansAreComputedInTheOrderSubmittedEvenIfTheLastIsNeededFirst() {
        SharedPlan a = SharedPlan.first().then(plan("a"), queued::add);
        SharedPlan b = a.then(plan("b"), queued::add);
        SharedPlan c = b.then(plan("c"), queued::add);

        // Only the first is handed over: each of the others only when the one before has ended.
        assertThat(queued).hasSize(1);
        assertThat(c.result()).isEqualTo(new PlanResult.GaveUp("c", 1));

        assertThat(computed).containsExactly("a", "b", "c");
        assertThat(a.result()).isEqualTo(new PlanResult.GaveUp("a", 1));
        queued.forEach(Runnable::run);
        assertThat(computed).containsExactly("a", "b", "c");
    }

    @Test
    void aPlanThatThrowsFailsOnlyItselfAndTheNextStillRuns() {
        SharedPlan failing = SharedPlan.first().then(() -> {
            throw new IllegalStateException("no tree");
        }, queued::add);
        SharedPlan next = failing.then(plan("next"), queued::add);

        assertThat(next.result()).isEqualTo(new PlanResult.GaveUp("next", 4));
        assertThatThrownBy(failing::result).isInstanceOf(IllegalStateException.class).hasMessage("no tree");
    }

    @Test
    void aPlanBegunOnAnotherThreadIsWaitedForNotComputedAgain() throws Exception {
        CountDownLatch begun = new CountDownLatch(1);
        CountDownLatch mayEnd = new CountDownLatch(1);
        AtomicInteger computations = new AtomicInteger();
        SharedPlan plan = SharedPlan.first().then(() -> {
            computations.incrementAndGet();
            begun.countDown();
            try {
                mayEnd.await();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            return new PlanResult.GaveUp("slow", 7);
        }, task -> new Thread(task, "planning-thread").start());
        assertThat(begun.await(10, TimeUnit.SECONDS)).isTrue();

        Thread ender = new Thread(() -> {
            sleepMillis(50);
            mayEnd.countDown();
        });
        ender.start();
        assertThat(plan.result()).isEqualTo(new PlanResult.GaveUp("slow", 7));

        assertThat(computations).hasValue(1);
        ender.join();
    }

    private static void sleepMillis(long millis) {
        try {
            Thread.sleep(millis);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
