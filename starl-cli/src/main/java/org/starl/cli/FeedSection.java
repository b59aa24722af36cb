package org.starl.cli;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.starl.json.JsonDocument;
import org.starl.json.JsonFields;
import org.starl.json.RobotSections;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.position.AddressRange;
import org.starl.runtime.position.FixPlausibility;
import org.starl.runtime.position.SourceFilter;

/**
 * The {@code positions} section of a robot config (docs/deployment.md): where the feed arrives,
 * this robot's name in it, how long a fix counts, the team's names, the other bodies' radius, the
 * believed senders and how far a body can move between fixes.
 *
 * @param port         the feed's UDP port
 * @param name         this robot's name in the feed
 * @param staleMicros  how old the last fix may be before the robot holds
 * @param team         the feed name of each robot of the team, with its id (may be empty)
 * @param bodyRadiusMm the radius assumed for the other bodies of the feed, mm
 * @param sources      the senders whose datagrams are believed
 * @param robotFixes   how far this robot and the team's robots can move between fixes
 * @param otherFixes   how far any other body of the feed can move between fixes
 */
record FeedSection(int port, String name, long staleMicros, Map<String, Integer> team, double bodyRadiusMm,
                   SourceFilter sources, FixPlausibility robotFixes, FixPlausibility otherFixes) {

    /** The section {@code positions} of {@code root}, for robot {@code id} of {@code robots} on {@code platform}. */
    static FeedSection read(JsonFields<RobotConfigException> root, int id, int robots, Platform platform)
            throws RobotConfigException {
        JsonFields<RobotConfigException> feed = root.object("positions").only("port", "name", "staleMs", "team",
                "bodyRadiusMm", "sources", "maxSpeedMmPerS", "otherMaxSpeedMmPerS", "jitterMm");
        JsonDocument<RobotConfigException> document = root.document();
        int port = RobotSections.feedPort(feed);
        String name = RobotSections.feedName(feed);
        long staleMicros = RobotSections.staleMicros(feed);
        Map<String, Integer> team = team(feed, name, id, robots);
        Double radius = feed.optionalNumber("bodyRadiusMm");
        double bodyRadiusMm = radius == null ? platform.defaults().radiusMm() : radius;
        if (!(bodyRadiusMm > 0 && bodyRadiusMm < Double.POSITIVE_INFINITY)) {
            throw document.error("positions.bodyRadiusMm", "must be a positive number of millimetres, was "
                    + bodyRadiusMm);
        }
        SourceFilter sources = sources(feed);
        FixPlausibility robotFixes = FixPlausibility.forPlatform(platform.defaults(), staleMicros);
        Double jitter = feed.optionalNumber("jitterMm");
        if (jitter != null) {
            if (!(jitter >= 0 && jitter < Double.POSITIVE_INFINITY)) {
                throw document.error("positions.jitterMm", "must be a number of millimetres >= 0, was " + jitter);
            }
            robotFixes = robotFixes.withJitter(jitter);
        }
        Double maxSpeed = feed.optionalNumber("maxSpeedMmPerS");
        if (maxSpeed != null) {
            robotFixes = robotFixes.withMaxSpeed(speed(maxSpeed, "positions.maxSpeedMmPerS", document));
        }
        Double otherSpeed = feed.optionalNumber("otherMaxSpeedMmPerS");
        FixPlausibility otherFixes = otherSpeed == null ? robotFixes.forOtherBodies()
                : robotFixes.withMaxSpeed(speed(otherSpeed, "positions.otherMaxSpeedMmPerS", document));
        return new FeedSection(port, name, staleMicros, team, bodyRadiusMm, sources, robotFixes, otherFixes);
    }

    /** The believed senders of position datagrams: any if none are given. */
    private static SourceFilter sources(JsonFields<RobotConfigException> feed) throws RobotConfigException {
        List<String> entries = feed.optionalStrings("sources");
        if (entries == null) {
            return SourceFilter.ANY;
        }
        if (entries.isEmpty()) {
            throw feed.document().error("positions.sources", "name at least one address or ADDRESS/PREFIX (leave the "
                    + "key out to accept fixes from any sender)");
        }
        List<AddressRange> ranges = new ArrayList<>();
        for (int i = 0; i < entries.size(); i++) {
            try {
                ranges.add(AddressRange.parse(entries.get(i)));
            } catch (IllegalArgumentException e) {
                throw feed.document().error("positions.sources[" + i + "]", e.getMessage());
            }
        }
        return SourceFilter.of(ranges);
    }

    private static double speed(double mmPerS, String field, JsonDocument<RobotConfigException> document)
            throws RobotConfigException {
        if (!(mmPerS > 0 && mmPerS < Double.POSITIVE_INFINITY)) {
            throw document.error(field, "must be a positive number of mm/s, was " + mmPerS);
        }
        return mmPerS;
    }

    /** The team's feed names in id order: one word each, no repeats, this robot's own at its id. */
    private static Map<String, Integer> team(JsonFields<RobotConfigException> feed, String feedName, int id,
                                             int robots) throws RobotConfigException {
        Map<String, Integer> team = new LinkedHashMap<>();
        List<String> names = feed.optionalStrings("team");
        if (names == null) {
            return team;
        }
        JsonDocument<RobotConfigException> document = feed.document();
        if (names.size() != robots) {
            throw document.error("positions.team", "names " + names.size() + " robots, but the group has " + robots);
        }
        for (int i = 0; i < names.size(); i++) {
            String name = names.get(i);
            if (name.trim().isEmpty() || name.matches(".*\\s.*")) {
                throw document.error("positions.team[" + i + "]", "must be one word, was '" + name + "'");
            }
            if (team.put(name, i) != null) {
                throw document.error("positions.team[" + i + "]", "names '" + name + "' twice");
            }
        }
        if (!feedName.equals(names.get(id))) {
            throw document.error("positions.team[" + id + "]", "must be this robot's positions.name '" + feedName
                    + "', was '" + names.get(id) + "'");
        }
        return team;
    }
}
