package org.starl.platforms.android.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.StringWriter;
import java.io.Writer;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.starl.platforms.irobotcreate.IRobotCreate;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.platform.PlatformParameters;

/**
 * The phone's trace: the project's trace writer with times from the robot's first event, and
 * a storage that fails kept as the reason, never thrown at the robot.
 */
class PhoneTraceTest {
    private static final long ORIGIN = 1_765_000_000_123_456L;
    private static final IRobotCreate CREATE = new IRobotCreate();
    private static final PlatformParameters P = CREATE.defaults();

    @Test
    void timesCountFromTheFirstEventAndTheRunEndsWithItsReason() {
        StringWriter out = new StringWriter();
        PhoneTrace trace = new PhoneTrace(out, 3, CREATE.name(), P);

        trace.position(ORIGIN, new ItemPosition(500, 500, 0), 0);
        trace.flags(ORIGIN + 60_001, true, false, false);
        trace.log(ORIGIN + 1_500_000, "arrived");
        trace.finish(ORIGIN + 9_000_001, "stopped from the phone");

        List<String> lines = out.toString().lines().toList();
        assertThat(lines.get(0)).startsWith("{\"ev\":\"meta\",\"format\":\"starl-trace/1\",\"scenario\":\"starl-android robot 3\"")
                .contains("\"platform\":\"irobot-create\"");
        assertThat(lines.subList(1, lines.size())).containsExactly(
                "{\"ev\":\"pos\",\"t\":0,\"robot\":3,\"x\":500,\"y\":500,\"z\":0,\"yaw\":0}",
                "{\"ev\":\"flags\",\"t\":0.060001,\"robot\":3,\"active\":true,\"done\":false,\"failed\":false}",
                "{\"ev\":\"log\",\"t\":1.5,\"robot\":3,\"text\":\"arrived\"}",
                "{\"ev\":\"end\",\"t\":9.000001,\"reason\":\"stopped from the phone\"}");
        assertThat(trace.failure()).isNull();
    }

    @Test
    void aStorageThatFailsIsKeptAsTheReasonAndTheRobotGoesOn() {
        Writer full = new Writer() {
            @Override
            public void write(char[] text, int offset, int length) throws IOException {
                throw new IOException("No space left on device");
            }

            @Override
            public void flush() {
            }

            @Override
            public void close() {
            }
        };
        PhoneTrace trace = new PhoneTrace(full, 0, CREATE.name(), P);
        trace.position(ORIGIN, new ItemPosition(1, 2, 0), 0);
        trace.flush();
        trace.finish(ORIGIN + 1, "stopped");
        assertThat(trace.failure()).isEqualTo("the trace cannot be written: No space left on device");
    }
}
