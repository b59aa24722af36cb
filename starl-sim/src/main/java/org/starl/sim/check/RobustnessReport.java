package org.starl.sim.check;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/** The robustness values of a trace, in the order of {@link Robustness#names}. */
public record RobustnessReport(List<RobustnessValue> values) {

    /** Copies the list. */
    public RobustnessReport {
        values = List.copyOf(values);
    }

    /** The value named {@code name}, e.g. {@code "D1"}; an IllegalArgumentException naming the known names if absent. */
    public double value(String name) {
        return find(name).orElseThrow(() -> new IllegalArgumentException("no robustness value '" + name
                + "' in this report; it has " + String.join(", ", names()))).value();
    }

    /** The value named {@code name}, if the report has it. */
    public Optional<RobustnessValue> find(String name) {
        for (RobustnessValue value : values) {
            if (value.name().equals(name)) {
                return Optional.of(value);
            }
        }
        return Optional.empty();
    }

    /** The names of the values, in order. */
    public List<String> names() {
        List<String> names = new ArrayList<>();
        for (RobustnessValue value : values) {
            names.add(value.name());
        }
        return names;
    }
}
