package org.starl.runtime.vars;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.time.ManualClock;
import org.starl.runtime.trace.TraceSink;

class VariableHolderTest {
    private final ManualClock clock = new ManualClock();
    private final List<String> events = new ArrayList<>();
    private final VariableHolder holder = new VariableHolder(clock, new TraceSink() {
        @Override
        public void position(long t, ItemPosition p, double yaw) {
            events.add("pos@" + t + " " + p);
        }

        @Override
        public void reachAvoid(long t, ItemPosition target, Obstacles unsafe) {
            events.add("reachavoid@" + t + " " + target);
        }

        @Override
        public void flags(long t, boolean active, boolean done, boolean failed) {
            events.add("flags@" + t + " " + active + done + failed);
        }
    });

    @Test
    void eachVariableHasOneWriter() {
        holder.claimProgramPort();
        holder.claimPositionPort();
        holder.claimControllerPort();
        assertThatThrownBy(holder::claimProgramPort).hasMessageContaining("program port").hasMessageContaining("already");
        assertThatThrownBy(holder::claimPositionPort).hasMessageContaining("position port");
        assertThatThrownBy(holder::claimControllerPort).hasMessageContaining("controller port");
    }

    @Test
    void aCallSetsTargetAndUnsafeAndRestartsTheFlags() {
        VariableHolder.ProgramPort program = holder.claimProgramPort();
        VariableHolder.ControllerPort controller = holder.claimControllerPort();
        controller.setFlags(ControlFlags.DONE);
        clock.advanceTo(500);
        program.doReachAvoid(ItemPosition.of(1000, 2000), Obstacles.NONE);
        assertThat(holder.targetPos()).isEqualTo(ItemPosition.of(1000, 2000));
        assertThat(holder.flags()).isEqualTo(ControlFlags.STARTED);
        assertThat(holder.reachAvoidCalls()).isEqualTo(1);
        assertThat(events).containsExactly("flags@0 falsetruefalse", "reachavoid@500 (1000.0, 2000.0, 0.0)",
                "flags@500 truefalsefalse");
    }

    @Test
    void theControllerCannotClaimActiveTogetherWithDoneOrFailed() {
        VariableHolder.ControllerPort controller = holder.claimControllerPort();
        assertThatThrownBy(() -> controller.setFlags(new ControlFlags(true, true, false))).hasMessageContaining("A1");
        assertThatThrownBy(() -> controller.setFlags(new ControlFlags(true, false, true))).hasMessageContaining("A1");
        assertThat(holder.flags()).isEqualTo(ControlFlags.IDLE);
    }

    @Test
    void unchangedFlagsAreNotReportedAgain() {
        VariableHolder.ControllerPort controller = holder.claimControllerPort();
        controller.setFlags(ControlFlags.FAILED);
        controller.setFlags(ControlFlags.FAILED);
        assertThat(events).containsExactly("flags@0 falsefalsetrue");
    }

    @Test
    void positionFixesAreRecordedWithTheirHeading() {
        VariableHolder.PositionPort sensor = holder.claimPositionPort();
        assertThat(holder.hasPosition()).isFalse();
        sensor.record(new ItemPosition(1, 2, 3), 0.5);
        assertThat(holder.currentPos()).isEqualTo(new ItemPosition(1, 2, 3));
        assertThat(holder.currentYawRad()).isEqualTo(0.5);
        assertThat(holder.hasPosition()).isTrue();
        assertThat(events).containsExactly("pos@0 (1.0, 2.0, 3.0)");
    }

    @Test
    void listenersHearEveryKindOfChangeInOrder() {
        List<String> heard = new ArrayList<>();
        holder.addListener(new VariableHolder.Listener() {
            @Override
            public void positionRecorded() {
                heard.add("position " + holder.currentPos());
            }

            @Override
            public void reachAvoidCalled() {
                heard.add("call " + holder.targetPos() + " " + holder.flags().active());
            }

            @Override
            public void flagsChanged() {
                heard.add("flags " + holder.flags());
            }
        });
        holder.claimPositionPort().record(ItemPosition.of(1, 1), 0);
        holder.claimProgramPort().doReachAvoid(ItemPosition.of(2, 2), Obstacles.NONE);
        holder.claimControllerPort().setFlags(ControlFlags.DONE);
        assertThat(heard).containsExactly(
                "position (1.0, 1.0, 0.0)",
                "flags ControlFlags[active=true, done=false, failed=false]",
                "call (2.0, 2.0, 0.0) true",
                "flags ControlFlags[active=false, done=true, failed=false]");
    }
    @Test
    void blockedIsSetThroughTheControllersPortAndClearedByTheNextCall() {
        VariableHolder.ProgramPort program = holder.claimProgramPort();
        VariableHolder.ControllerPort controller = holder.claimControllerPort();
        List<String> heard = new ArrayList<>();
        holder.addListener(new VariableHolder.Listener() {
            @Override
            public void reachAvoidCalled() {
                heard.add("call, blocked " + holder.blocked());
            }

            @Override
            public void blockedChanged() {
                heard.add("blocked " + holder.blocked());
            }
        });
        assertThat(holder.blocked()).as("before any call").isFalse();
        program.doReachAvoid(ItemPosition.of(1000, 0), Obstacles.NONE);
        // The controller gives the call up: no progress.
        controller.setFlags(ControlFlags.GAVE_UP);
        controller.setBlocked(true);
        controller.setBlocked(true);
        assertThat(holder.blocked()).isTrue();
        assertThat(holder.flags()).isEqualTo(ControlFlags.GAVE_UP);
        clock.advanceTo(1_000_000);
        assertThat(holder.blocked()).as("it stays set until the next call").isTrue();
        program.doReachAvoid(ItemPosition.of(0, 1000), Obstacles.NONE);
        assertThat(holder.blocked()).isFalse();
        assertThat(heard).containsExactly("call, blocked false", "blocked true", "blocked false",
                "call, blocked false");
    }

    @Test
    void aCallThatIsNotGivenUpLeavesBlockedFalse() {
        VariableHolder.ProgramPort program = holder.claimProgramPort();
        VariableHolder.ControllerPort controller = holder.claimControllerPort();
        program.doReachAvoid(ItemPosition.of(1000, 0), Obstacles.NONE);
        controller.setFlags(ControlFlags.DONE);
        assertThat(holder.blocked()).isFalse();
        controller.setBlocked(true);
        controller.setBlocked(false);
        assertThat(holder.blocked()).as("the controller may take it back").isFalse();
    }
}
