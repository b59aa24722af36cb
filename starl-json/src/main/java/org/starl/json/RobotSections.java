package org.starl.json;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.net.GroupKey;

/**
 * The keys a robot's config has wherever the robot runs, read by one reader: the robot config of
 * {@code starl run} (ROBOT.json) and the phone's config spell {@code id}, {@code participants},
 * {@code port}, {@code group}, {@code groupKey}, {@code positions.port}, {@code positions.name},
 * {@code positions.staleMs}, {@code world} and {@code inputs} alike and mean the same by them
 * (docs/deployment.md). The world's obstacles are a scenario's, read by {@link ObstacleJson}
 * under a scenario's rules.
 */
public final class RobotSections {
    /** The largest config file, bytes (1 MiB): a config names a room, not a map of it. */
    public static final long MAX_FILE_BYTES = 1024L * 1024;
    /** The largest coordinate, either way, millimetres: a scenario's (1,000 km). */
    public static final double MAX_COORDINATE_MM = ObstacleJson.WRITTEN_MAX_COORDINATE_MM;
    /** How deep, how long and how many values a config may have, checked while it is read. */
    public static final JsonReadLimits READ_LIMITS = new JsonReadLimits(32, 64 * 1024, 100, 1_000, 1_000_000);
    /** A robot's obstacles take what a scenario's do, under the same rules. */
    public static final ObstacleJson OBSTACLES = ObstacleJson.written(MAX_COORDINATE_MM);
    /** {@code positions.staleMs} when left out. */
    public static final double DEFAULT_STALE_MS = 500;
    /** {@code group} when left out. */
    public static final int DEFAULT_GROUP = 1;

    /** The workspace's corners and its obstacles. */
    public record World(ItemPosition min, ItemPosition max, Obstacles obstacles) {
    }

    private RobotSections() {
    }

    /** {@code id}: 0..65535. */
    public static <E extends Exception> int id(JsonFields<E> root) throws E {
        int id = root.integer("id");
        if (id < 0 || id > 0xFFFF) {
            throw root.document().error(root.at("id"), "must be in 0..65535, was " + id);
        }
        return id;
    }

    /** {@code participants}: every robot's {@code HOST:PORT} in id order, or null if left out. */
    public static <E extends Exception> List<InetSocketAddress> participants(JsonFields<E> root) throws E {
        List<String> texts = root.optionalStrings("participants");
        if (texts == null) {
            return null;
        }
        List<InetSocketAddress> addresses = new ArrayList<>();
        for (int i = 0; i < texts.size(); i++) {
            addresses.add(address(texts.get(i), root.at("participants") + "[" + i + "]", root.document()));
        }
        return addresses;
    }

    /** {@code text} as {@code HOST:PORT}, the value at {@code keyPath}. */
    public static <E extends Exception> InetSocketAddress address(String text, String keyPath,
                                                                  JsonDocument<E> document) throws E {
        int colon = text.lastIndexOf(':');
        if (colon <= 0) {
            throw document.error(keyPath, "expected HOST:PORT, found " + text);
        }
        int port;
        try {
            port = Integer.parseInt(text.substring(colon + 1));
        } catch (NumberFormatException e) {
            throw document.error(keyPath, "expected HOST:PORT, found " + text);
        }
        port(port, keyPath, document);
        try {
            return new InetSocketAddress(InetAddress.getByName(text.substring(0, colon)), port);
        } catch (UnknownHostException e) {
            throw document.error(keyPath, "unknown host " + text.substring(0, colon));
        }
    }

    /** {@code port}, the value at {@code keyPath}, in 1..65535. */
    public static <E extends Exception> int port(int port, String keyPath, JsonDocument<E> document) throws E {
        if (port < 1 || port > 65535) {
            throw document.error(keyPath, "a port is in 1..65535, was " + port);
        }
        return port;
    }

    /** {@code group}: the group id every frame carries, {@link #DEFAULT_GROUP} if left out. */
    public static <E extends Exception> int group(JsonFields<E> root) throws E {
        Integer group = root.optionalInteger("group");
        return group == null ? DEFAULT_GROUP : group;
    }

    /**
     * {@code groupKey}: exactly one of {@code passphrase} and {@code file} (at least 16 bytes); a
     * relative file is relative to {@code dir}.
     */
    public static <E extends Exception> GroupKey groupKey(JsonFields<E> root, Path dir) throws E {
        JsonFields<E> groupKey = root.object("groupKey").only("passphrase", "file");
        JsonDocument<E> document = root.document();
        if (groupKey.has("passphrase") == groupKey.has("file")) {
            throw document.error(groupKey.path(), "give exactly one of passphrase and file");
        }
        if (groupKey.has("passphrase")) {
            try {
                return GroupKey.fromPassphrase(groupKey.string("passphrase"));
            } catch (IllegalArgumentException e) {
                throw document.error(groupKey.at("passphrase"), e.getMessage());
            }
        }
        Path keyFile = resolve(dir, groupKey.string("file"));
        byte[] secret;
        try {
            secret = Files.readAllBytes(keyFile);
        } catch (NoSuchFileException e) {
            throw document.error(groupKey.at("file"), "no such file " + keyFile);
        } catch (IOException e) {
            throw document.error(groupKey.at("file"), "cannot read " + keyFile + ": " + e.getMessage());
        }
        try {
            return GroupKey.of(secret);
        } catch (IllegalArgumentException e) {
            throw document.error(groupKey.at("file"), keyFile + ": " + e.getMessage());
        }
    }

    /** {@code positions.port}: the feed's UDP port. */
    public static <E extends Exception> int feedPort(JsonFields<E> positions) throws E {
        return port(positions.integer("port"), positions.at("port"), positions.document());
    }

    /** {@code positions.name}: this robot's name in the feed, one word. */
    public static <E extends Exception> String feedName(JsonFields<E> positions) throws E {
        String name = positions.string("name");
        if (name.trim().isEmpty() || name.matches(".*\\s.*")) {
            throw positions.document().error(positions.at("name"), "must be one word, was '" + name + "'");
        }
        return name;
    }

    /** {@code positions.staleMs}, positive, {@link #DEFAULT_STALE_MS} if left out; in microseconds. */
    public static <E extends Exception> long staleMicros(JsonFields<E> positions) throws E {
        Double given = positions.optionalNumber("staleMs");
        double staleMs = given == null ? DEFAULT_STALE_MS : given;
        if (!(staleMs > 0)) {
            throw positions.document().error(positions.at("staleMs"), "must be positive, was " + staleMs);
        }
        return Math.round(staleMs * 1000);
    }

    /**
     * {@code world}: {@code min} and {@code max} ({@code [x, y]} or {@code [x, y, z]}, max above min)
     * and the {@code obstacles}, every type a scenario takes.
     */
    public static <E extends Exception> World world(JsonFields<E> root) throws E {
        JsonFields<E> world = root.object("world").only("min", "max", "obstacles");
        JsonDocument<E> document = root.document();
        ItemPosition min = point(world.value("min"), world.at("min"), document);
        ItemPosition max = point(world.value("max"), world.at("max"), document);
        if (!(min.x() < max.x() && min.y() < max.y() && min.z() <= max.z())) {
            throw document.error(world.at("max"), "must lie above world.min in every coordinate");
        }
        List<Obstacle> obstacles = new ArrayList<>();
        if (world.has("obstacles")) {
            JsonNode list = world.array("obstacles");
            for (int i = 0; i < list.size(); i++) {
                obstacles.add(OBSTACLES.obstacle(list.get(i), world.at("obstacles") + "[" + i + "]",
                        document.obstacleErrors()));
            }
        }
        return new World(min, max, new Obstacles(obstacles));
    }

    /** {@code inputs.waypoints}: what {@code getInput()} returns; empty if left out. */
    public static <E extends Exception> List<ItemPosition> waypoints(JsonFields<E> root) throws E {
        List<ItemPosition> inputs = new ArrayList<>();
        JsonFields<E> section = root.optionalObject("inputs");
        if (section == null) {
            return inputs;
        }
        section.only("waypoints");
        if (section.has("waypoints")) {
            JsonNode waypoints = section.array("waypoints");
            for (int i = 0; i < waypoints.size(); i++) {
                inputs.add(point(waypoints.get(i), section.at("waypoints") + "[" + i + "]", root.document()));
            }
        }
        return inputs;
    }

    /** A point {@code [x, y]} or {@code [x, y, z]} in millimetres (z 0 if left out), the value at {@code keyPath}. */
    public static <E extends Exception> ItemPosition point(JsonNode xyz, String keyPath, JsonDocument<E> document)
            throws E {
        if (!xyz.isArray()) {
            throw document.error(keyPath, "expected [x, y] or [x, y, z] in millimetres, found "
                    + JsonDocument.describe(xyz));
        }
        if (xyz.size() != 2 && xyz.size() != 3) {
            throw document.error(keyPath, "expected [x, y] or [x, y, z] in millimetres, found " + xyz.size()
                    + " numbers");
        }
        double[] values = new double[3];
        for (int i = 0; i < xyz.size(); i++) {
            JsonNode value = xyz.get(i);
            if (!value.isNumber() || !(Math.abs(value.doubleValue()) <= MAX_COORDINATE_MM)) {
                throw document.error(keyPath + "[" + i + "]", "expected a number of millimetres from "
                        + "-1,000,000,000 to 1,000,000,000, found " + JsonDocument.describe(value));
            }
            values[i] = value.doubleValue();
        }
        return new ItemPosition(values[0], values[1], values[2]);
    }

    /** {@code path}, relative to {@code dir} unless absolute. */
    public static Path resolve(Path dir, String path) {
        Path p = dir.getFileSystem().getPath(path);
        return p.isAbsolute() ? p : dir.resolve(p).normalize();
    }
}
