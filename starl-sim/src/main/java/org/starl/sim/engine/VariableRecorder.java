package org.starl.sim.engine;

import java.util.List;
import java.util.Objects;
import org.starl.runtime.trace.TraceWriter;

/**
 * The recorded variables of one robot's program ({@code record} in a scenario, {@code starl sim
 * --record}): their values at time 0, then after each block's effect those that changed, as the
 * trace's {@code var} events. A change is told by comparing the value with the one last written.
 */
final class VariableRecorder {
    private final int robot;
    private final TraceWriter trace;
    private final List<ProgramVariables.Variable> variables;
    private final Object[] written;

    VariableRecorder(int robot, TraceWriter trace, List<ProgramVariables.Variable> variables) {
        this.robot = robot;
        this.trace = trace;
        this.variables = List.copyOf(variables);
        this.written = new Object[variables.size()];
    }

    /** Every recorded variable's value, at the start of the run. */
    void initial(long timeMicros) {
        for (int i = 0; i < variables.size(); i++) {
            written[i] = variables.get(i).traceValue();
            trace.variable(timeMicros, robot, variables.get(i).name(), written[i]);
        }
    }

    /** After a block's effect: the values that changed. */
    void afterBlock(long timeMicros) {
        for (int i = 0; i < variables.size(); i++) {
            Object value = variables.get(i).traceValue();
            if (!Objects.equals(value, written[i])) {
                written[i] = value;
                trace.variable(timeMicros, robot, variables.get(i).name(), value);
            }
        }
    }
}
