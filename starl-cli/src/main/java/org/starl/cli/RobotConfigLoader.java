package org.starl.cli;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonMappingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.MapperFeature;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.NullNode;
import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.TreeSet;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.UdpConfig;
import org.starl.runtime.platform.LinkSettings;
import org.starl.runtime.platform.LinkSettingsException;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.Platforms;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.position.AddressRange;
import org.starl.runtime.position.FixPlausibility;
import org.starl.runtime.position.SourceFilter;
import org.starl.json.JsonSyntax;
import org.starl.json.ObstacleJson;
import org.starl.sim.scenario.ScenarioLimits;

/**
 * Reads a robot config (docs/deployment.md) strictly: an unknown key, a wrong type, a missing
 * field, a device or key file that cannot be opened, an unknown platform is one
 * {@link RobotConfigException} naming the field. Relative paths are relative to the file.
 */
final class RobotConfigLoader {
    static final double DEFAULT_STALE_MS = 500;
    static final int DEFAULT_GROUP = 1;
    /** A robot's obstacles take what a scenario's do, under the same rules. */
    private static final ObstacleJson OBSTACLES = ObstacleJson.written(ScenarioLimits.MAX_COORDINATE_MM);

    private final ObjectMapper mapper = JsonMapper.builder()
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .disable(MapperFeature.ALLOW_COERCION_OF_SCALARS)
            .disable(DeserializationFeature.ACCEPT_FLOAT_AS_INT)
            .build();

    RobotConfig load(Path file) throws RobotConfigException {
        String json;
        try {
            json = Files.readString(file);
        } catch (NoSuchFileException e) {
            throw new RobotConfigException(file, "", "no such file");
        } catch (IOException e) {
            throw new RobotConfigException(file, "", "cannot read the file: " + e.getMessage());
        }
        RobotConfigFile raw = parse(file, json);
        return new Resolver(file).resolve(raw);
    }

    private RobotConfigFile parse(Path file, String json) throws RobotConfigException {
        try {
            RobotConfigFile raw = mapper.readValue(json, RobotConfigFile.class);
            if (raw == null) {
                throw new RobotConfigException(file, "", "the file holds null; a robot config is a JSON object");
            }
            return raw;
        } catch (UnrecognizedPropertyException e) {
            List<JsonMappingException.Reference> path = e.getPath();
            TreeSet<String> known = new TreeSet<>();
            for (Object id : e.getKnownPropertyIds()) {
                known.add(String.valueOf(id));
            }
            throw new RobotConfigException(file, render(path.subList(0, Math.max(0, path.size() - 1))),
                    "unknown key '" + e.getPropertyName() + "'; known keys here: " + String.join(", ", known));
        } catch (MismatchedInputException e) {
            throw new RobotConfigException(file, render(e.getPath()), "expected " + describe(e.getTargetType())
                    + at(e));
        } catch (JsonMappingException e) {
            // Not the library's words, which name its classes: the key, and what stands there.
            throw new RobotConfigException(file, render(e.getPath()), "a value that cannot be used" + at(e));
        } catch (JsonProcessingException e) {
            throw new RobotConfigException(file, "", "invalid JSON at line " + e.getLocation().getLineNr() + ", column "
                    + e.getLocation().getColumnNr() + ": " + JsonSyntax.describe(e, json, "file"));
        }
    }

    private static String render(List<JsonMappingException.Reference> path) {
        StringBuilder text = new StringBuilder();
        for (JsonMappingException.Reference step : path) {
            if (step.getFieldName() != null) {
                text.append(text.length() == 0 ? "" : ".").append(step.getFieldName());
            } else if (step.getIndex() >= 0) {
                text.append('[').append(step.getIndex()).append(']');
            }
        }
        return text.toString();
    }

    /** Where the value at fault stands, {@code " (line 3, column 9)"}, or "" if the reader did not say. */
    private static String at(JsonProcessingException e) {
        if (e.getLocation() == null || e.getLocation().getLineNr() < 1) {
            return "";
        }
        return " (line " + e.getLocation().getLineNr() + ", column " + e.getLocation().getColumnNr() + ")";
    }

    private static String describe(Class<?> type) {
        if (type == null) {
            return "another value";
        }
        if (type == Double.class || type == double.class) {
            return "a number";
        }
        if (type == Integer.class || type == int.class) {
            return "an integer";
        }
        if (type == String.class) {
            return "a string";
        }
        if (List.class.isAssignableFrom(type)) {
            return "an array";
        }
        return "an object";
    }

    /** Checks what Jackson cannot and builds the runtime's values. */
    private static final class Resolver {
        private final Path file;
        private final Path dir;

        Resolver(Path file) {
            this.file = file;
            Path parent = file.toAbsolutePath().getParent();
            this.dir = parent == null ? Path.of(".") : parent;
        }

        RobotConfig resolve(RobotConfigFile raw) throws RobotConfigException {
            int id = required(raw.id(), "id");
            if (id < 0 || id > 0xFFFF) {
                throw error("id", "must be in 0..65535, was " + id);
            }
            int groupId = raw.group() == null ? DEFAULT_GROUP : raw.group();
            GroupKey key = key(raw.groupKey());
            UdpConfig udp;
            int robots;
            if (raw.participants() != null && raw.multicast() != null) {
                throw error("multicast", "give either participants or multicast, not both");
            }
            if (raw.participants() != null) {
                Map<Integer, InetSocketAddress> peers = new TreeMap<>();
                for (int i = 0; i < raw.participants().size(); i++) {
                    peers.put(i, address(raw.participants().get(i), "participants[" + i + "]"));
                }
                robots = peers.size();
                if (id >= robots) {
                    throw error("id", id + " has no address in participants (" + robots + " given, ids 0.."
                            + (robots - 1) + ")");
                }
                if (raw.robots() != null && raw.robots() != robots) {
                    throw error("robots", raw.robots() + " disagrees with the " + robots + " participants");
                }
                int port = raw.port() == null ? peers.get(id).getPort() : port(raw.port(), "port");
                udp = UdpConfig.unicast(id, new InetSocketAddress(port), peers);
            } else if (raw.multicast() != null) {
                InetSocketAddress group = address(raw.multicast(), "multicast");
                if (!group.getAddress().isMulticastAddress()) {
                    throw error("multicast", group.getAddress().getHostAddress() + " is not a multicast address");
                }
                robots = required(raw.robots(), "robots");
                if (robots < 1 || id >= robots) {
                    throw error("robots", "must be more than the id " + id + ", was " + robots);
                }
                int port = raw.port() == null ? group.getPort() : port(raw.port(), "port");
                udp = UdpConfig.multicast(id, new InetSocketAddress(port), group);
            } else {
                throw error("participants", "missing: give the participants' addresses or a multicast group");
            }
            JsonNode platformSection = required(raw.platform(), "platform");
            if (!platformSection.isObject()) {
                throw error("platform", "expected an object with the platform's name and how to reach the robot");
            }
            JsonNode name = platformSection.get("name");
            if (name == null || name.isNull()) {
                throw error("platform.name", "missing");
            }
            if (!name.isTextual()) {
                throw error("platform.name", "expected a string, found " + name);
            }
            Platform platform;
            try {
                platform = Platforms.named(name.asText());
            } catch (IllegalArgumentException e) {
                throw error("platform.name", e.getMessage());
            }
            RobotLink.Opener link;
            try {
                link = platform.link(new LinkSettings(linkValues(platformSection), dir));
            } catch (LinkSettingsException e) {
                throw error("platform." + e.key(), e.getMessage());
            }
            RobotConfigFile.FeedFile feedFile = required(raw.positions(), "positions");
            int feedPort = port(required(feedFile.port(), "positions.port"), "positions.port");
            String feedName = required(feedFile.name(), "positions.name");
            if (feedName.isBlank() || feedName.matches(".*\\s.*")) {
                throw error("positions.name", "must be one word, was '" + feedName + "'");
            }
            double staleMs = feedFile.staleMs() == null ? DEFAULT_STALE_MS : feedFile.staleMs();
            if (!(staleMs > 0)) {
                throw error("positions.staleMs", "must be positive, was " + staleMs);
            }
            Map<String, Integer> team = team(feedFile.team(), feedName, id, robots);
            double bodyRadiusMm = feedFile.bodyRadiusMm() == null ? platform.defaults().radiusMm()
                    : feedFile.bodyRadiusMm();
            if (!(bodyRadiusMm > 0 && bodyRadiusMm < Double.POSITIVE_INFINITY)) {
                throw error("positions.bodyRadiusMm", "must be a positive number of millimetres, was " + bodyRadiusMm);
            }
            SourceFilter sources = sources(feedFile.sources());
            long staleMicros = Math.round(staleMs * 1000);
            FixPlausibility robotFixes = FixPlausibility.forPlatform(platform.defaults(), staleMicros);
            if (feedFile.jitterMm() != null) {
                robotFixes = robotFixes.withJitter(nonNegative(feedFile.jitterMm(), "positions.jitterMm"));
            }
            if (feedFile.maxSpeedMmPerS() != null) {
                robotFixes = robotFixes.withMaxSpeed(speed(feedFile.maxSpeedMmPerS(), "positions.maxSpeedMmPerS"));
            }
            FixPlausibility otherFixes = feedFile.otherMaxSpeedMmPerS() == null ? robotFixes.forOtherBodies()
                    : robotFixes.withMaxSpeed(speed(feedFile.otherMaxSpeedMmPerS(), "positions.otherMaxSpeedMmPerS"));
            RobotConfigFile.WorldFile world = required(raw.world(), "world");
            ItemPosition min = point(required(world.min(), "world.min"), "world.min");
            ItemPosition max = point(required(world.max(), "world.max"), "world.max");
            if (!(min.x() < max.x() && min.y() < max.y() && min.z() <= max.z())) {
                throw error("world.max", "must lie above world.min in every coordinate");
            }
            List<Obstacle> obstacles = new ArrayList<>();
            List<JsonNode> obstacleFiles = world.obstacles() == null ? List.of() : world.obstacles();
            for (int i = 0; i < obstacleFiles.size(); i++) {
                JsonNode obstacle = obstacleFiles.get(i) == null ? NullNode.getInstance() : obstacleFiles.get(i);
                obstacles.add(OBSTACLES.obstacle(obstacle, "world.obstacles[" + i + "]", this::error));
            }
            List<ItemPosition> inputs = new ArrayList<>();
            if (raw.inputs() != null && raw.inputs().waypoints() != null) {
                List<List<Double>> waypoints = raw.inputs().waypoints();
                for (int i = 0; i < waypoints.size(); i++) {
                    inputs.add(point(waypoints.get(i), "inputs.waypoints[" + i + "]"));
                }
            }
            Path trace = raw.trace() == null ? null : resolve(raw.trace());
            return new RobotConfig(id, robots, udp, groupId, key, platform, link,
                    new InetSocketAddress(feedPort), feedName, staleMicros, team, bodyRadiusMm, sources, robotFixes,
                    otherFixes, min, max, new Obstacles(obstacles), inputs, trace);
        }

        /** The believed senders of position datagrams: any if none are given. */
        private SourceFilter sources(List<String> entries) throws RobotConfigException {
            if (entries == null) {
                return SourceFilter.ANY;
            }
            if (entries.isEmpty()) {
                throw error("positions.sources", "name at least one address or ADDRESS/PREFIX (leave the key out to "
                        + "accept fixes from any sender)");
            }
            List<AddressRange> ranges = new ArrayList<>();
            for (int i = 0; i < entries.size(); i++) {
                try {
                    ranges.add(AddressRange.parse(entries.get(i)));
                } catch (IllegalArgumentException e) {
                    throw error("positions.sources[" + i + "]", e.getMessage());
                }
            }
            return SourceFilter.of(ranges);
        }

        private double speed(double mmPerS, String field) throws RobotConfigException {
            if (!(mmPerS > 0 && mmPerS < Double.POSITIVE_INFINITY)) {
                throw error(field, "must be a positive number of mm/s, was " + mmPerS);
            }
            return mmPerS;
        }

        private double nonNegative(double mm, String field) throws RobotConfigException {
            if (!(mm >= 0 && mm < Double.POSITIVE_INFINITY)) {
                throw error(field, "must be a number of millimetres >= 0, was " + mm);
            }
            return mm;
        }

        /** The team's feed names in id order: one word each, no repeats, this robot's own at its id. */
        private Map<String, Integer> team(List<String> names, String feedName, int id, int robots)
                throws RobotConfigException {
            Map<String, Integer> team = new LinkedHashMap<>();
            if (names == null) {
                return team;
            }
            if (names.size() != robots) {
                throw error("positions.team", "names " + names.size() + " robots, but the group has " + robots);
            }
            for (int i = 0; i < names.size(); i++) {
                String name = names.get(i);
                if (name == null || name.isBlank() || name.matches(".*\\s.*")) {
                    throw error("positions.team[" + i + "]", "must be one word, was '" + name + "'");
                }
                if (team.put(name, i) != null) {
                    throw error("positions.team[" + i + "]", "names '" + name + "' twice");
                }
            }
            if (!feedName.equals(names.get(id))) {
                throw error("positions.team[" + id + "]", "must be this robot's positions.name '" + feedName
                        + "', was '" + names.get(id) + "'");
            }
            return team;
        }

        private GroupKey key(RobotConfigFile.GroupKeyFile raw) throws RobotConfigException {
            RobotConfigFile.GroupKeyFile groupKey = required(raw, "groupKey");
            if ((groupKey.passphrase() == null) == (groupKey.file() == null)) {
                throw error("groupKey", "give exactly one of passphrase and file");
            }
            if (groupKey.passphrase() != null) {
                try {
                    return GroupKey.fromPassphrase(groupKey.passphrase());
                } catch (IllegalArgumentException e) {
                    throw error("groupKey.passphrase", e.getMessage());
                }
            }
            Path keyFile = resolve(groupKey.file());
            byte[] secret;
            try {
                secret = Files.readAllBytes(keyFile);
            } catch (NoSuchFileException e) {
                throw error("groupKey.file", "no such file " + keyFile);
            } catch (IOException e) {
                throw error("groupKey.file", "cannot read " + keyFile + ": " + e.getMessage());
            }
            try {
                return GroupKey.of(secret);
            } catch (IllegalArgumentException e) {
                throw error("groupKey.file", keyFile + ": " + e.getMessage());
            }
        }

        /** The platform section's keys but its name, as the platform reads them. */
        private static Map<String, Object> linkValues(JsonNode section) {
            Map<String, Object> values = new LinkedHashMap<>();
            for (Map.Entry<String, JsonNode> field : section.properties()) {
                if (field.getKey().equals("name")) {
                    continue;
                }
                JsonNode value = field.getValue();
                Object plain;
                if (value.isTextual()) {
                    plain = value.asText();
                } else if (value.isIntegralNumber() && value.canConvertToInt()) {
                    plain = value.intValue();
                } else if (value.isNumber()) {
                    plain = value.doubleValue();
                } else if (value.isBoolean()) {
                    plain = value.booleanValue();
                } else {
                    plain = value.toString();
                }
                values.put(field.getKey(), value.isNull() ? null : plain);
            }
            return values;
        }

        private InetSocketAddress address(String text, String field) throws RobotConfigException {
            int colon = text == null ? -1 : text.lastIndexOf(':');
            if (colon <= 0) {
                throw error(field, "expected HOST:PORT, found " + text);
            }
            int port;
            try {
                port = Integer.parseInt(text.substring(colon + 1));
            } catch (NumberFormatException e) {
                throw error(field, "expected HOST:PORT, found " + text);
            }
            port(port, field);
            try {
                return new InetSocketAddress(InetAddress.getByName(text.substring(0, colon)), port);
            } catch (UnknownHostException e) {
                throw error(field, "unknown host " + text.substring(0, colon));
            }
        }

        private int port(int port, String field) throws RobotConfigException {
            if (port < 1 || port > 65535) {
                throw error(field, "a port is in 1..65535, was " + port);
            }
            return port;
        }

        private ItemPosition point(List<Double> xyz, String field) throws RobotConfigException {
            if (xyz.size() != 2 && xyz.size() != 3) {
                throw error(field, "expected [x, y] or [x, y, z] in millimetres, found " + xyz.size() + " numbers");
            }
            for (Double v : xyz) {
                if (v == null || v.isNaN() || v.isInfinite()) {
                    throw error(field, "expected finite numbers, found " + xyz);
                }
            }
            return new ItemPosition(xyz.get(0), xyz.get(1), xyz.size() == 3 ? xyz.get(2) : 0);
        }

        private Path resolve(String path) {
            Path p = Path.of(path);
            return p.isAbsolute() ? p : dir.resolve(p).normalize();
        }

        private <T> T required(T value, String field) throws RobotConfigException {
            if (value == null) {
                throw error(field, "missing");
            }
            return value;
        }

        private RobotConfigException error(String field, String message) {
            return new RobotConfigException(file, field, message);
        }
    }
}
