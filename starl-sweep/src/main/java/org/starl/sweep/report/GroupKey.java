package org.starl.sweep.report;

import java.util.Comparator;
import java.util.Objects;

/**
 * What a group of runs shares: the app, the team and, in a table by a parameter, that
 * parameter's value.
 *
 * @param app   the app
 * @param team  the team
 * @param value the parameter's value: a {@link Double}, a {@link String}, or null (runs
 *              without one, and every group of the app × team table)
 */
record GroupKey(String app, String team, Object value) {
    /**
     * App, then team, each by its characters (nulls last); then the value: numbers up, then
     * texts by their characters, then null. The report lists its groups, and the figures their
     * series and colours, in this order, so the same table gives the same report.
     */
    static final Comparator<GroupKey> ORDER = Comparator
            .comparing(GroupKey::app, Comparator.nullsLast(Comparator.<String>naturalOrder()))
            .thenComparing(GroupKey::team, Comparator.nullsLast(Comparator.<String>naturalOrder()))
            .thenComparing(GroupKey::value, Comparator.nullsLast(GroupKey::compareValues));

    /** The app and team, as the figures' legends and axes name them. */
    String appAndTeam() {
        return app + " · " + team;
    }

    /** The same app and team, without a value. */
    GroupKey withoutValue() {
        return new GroupKey(app, team, null);
    }

    private static int compareValues(Object a, Object b) {
        if (a instanceof Double x && b instanceof Double y) {
            return Double.compare(x, y);
        }
        if (a instanceof Double) {
            return -1;
        }
        if (b instanceof Double) {
            return 1;
        }
        return Objects.toString(a).compareTo(Objects.toString(b));
    }
}
