package org.starl.sim.export;

import java.util.List;

/**
 * The tables {@code starl export} writes: one per kind of trace event, with the event's fields
 * as columns (the trace format of docs/reference/trace.md). Nested values that are not a single
 * number or word (an unsafe set, a plan's way-points, a shared array, a recorded position) are
 * kept as JSON text in their cell.
 */
public final class TraceTables {
    /** Every robot of the header, with the parameters the checker judges by. */
    public static final CsvTable ROBOTS = CsvTable.of("robots.csv", "meta",
            "id", "platform", "qdMm", "dtS", "radiusMm", "dims");

    /** How the run ended: one row. */
    public static final CsvTable RUN = CsvTable.of("run.csv", "end", "scenario", "seed", "t", "reason");

    /** The tables of events, one row per event line. */
    public static final List<CsvTable> EVENTS = List.of(
            CsvTable.of("positions.csv", "pos", "t", "robot", "x", "y", "z", "yaw"),
            CsvTable.of("flags.csv", "flags", "t", "robot", "active", "done", "failed"),
            CsvTable.of("calls.csv", "reachavoid", "t", "robot", "target.x", "target.y", "target.z", "unsafe"),
            CsvTable.of("plans.csv", "plan", "t", "robot", "lengthMm", "nodes", "waypoints"),
            CsvTable.of("giveups.csv", "giveup", "t", "robot", "reason", "nodes"),
            CsvTable.of("blocks.csv", "block", "t", "robot", "name"),
            CsvTable.of("shared.csv", "shared", "t", "robot", "name", "owner", "value"),
            CsvTable.of("variables.csv", "var", "t", "robot", "name", "value"),
            CsvTable.of("logs.csv", "log", "t", "robot", "text"),
            CsvTable.of("contacts.csv", "contact", "t", "robot", "with"),
            CsvTable.of("stops.csv", "stopped", "t", "robot", "reason"),
            CsvTable.of("faults.csv", "fault", "t", "kind", "robot", "groups"));

    private TraceTables() {
    }
}
