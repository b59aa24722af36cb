package org.starl.platforms.android;

import java.io.IOException;
import java.io.InputStream;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.TreeMap;
import org.starl.runtime.geom.BoxObstacle;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacle;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.net.GroupKey;

/**
 * A phone's robot config: the keys of ROBOT.json flattened into a properties file, with the
 * Create reached over Bluetooth (docs/deployment.md lists the keys). A properties file
 * because the phone has no JSON binding that works on API level 26 without extra jars.
 *
 * @param id          this robot's participant id
 * @param peers       every participant's address, self included, by id
 * @param port        the local UDP port
 * @param groupId     the group's id in every frame
 * @param key         the group key
 * @param bluetooth   the Create's Bluetooth serial adapter
 * @param feedPort    the position feed's UDP port
 * @param feedName    this robot's name in the feed
 * @param staleMicros how old the last fix may be before the robot holds
 * @param worldMin    the world's lower corner
 * @param worldMax    the world's upper corner
 * @param obstacles   the known obstacles
 * @param inputs      the program's input way-points
 * @param program     the program's class name
 */
public record PhoneConfig(int id, Map<Integer, InetSocketAddress> peers, int port, int groupId, GroupKey key,
                          String bluetooth, int feedPort, String feedName, long staleMicros, ItemPosition worldMin,
                          ItemPosition worldMax, Obstacles obstacles, List<ItemPosition> inputs, String program) {

    /** Reads {@code file}; relative key files are relative to the working directory. */
    public static PhoneConfig load(String file) throws IOException {
        Properties properties = new Properties();
        try (InputStream in = Files.newInputStream(Paths.get(file))) {
            properties.load(in);
        }
        return parse(properties);
    }

    /**
     * The config in {@code p}.
     *
     * @throws IllegalArgumentException naming the key, if one is missing, unknown or wrong
     * @throws IOException              if the key file cannot be read
     */
    public static PhoneConfig parse(Properties p) throws IOException {
        String[] known = {"id", "participants", "port", "group", "groupKey.passphrase", "groupKey.file", "bluetooth",
            "positions.port", "positions.name", "positions.staleMs", "world.min", "world.max", "world.obstacles",
            "inputs.waypoints", "program"};
        for (String name : p.stringPropertyNames()) {
            boolean ok = false;
            for (String k : known) {
                ok |= k.equals(name);
            }
            if (!ok) {
                throw new IllegalArgumentException("unknown key '" + name + "'; known keys: " + String.join(", ", known));
            }
        }
        int id = integer(p, "id");
        Map<Integer, InetSocketAddress> peers = new TreeMap<>();
        String[] addresses = required(p, "participants").split(",");
        for (int i = 0; i < addresses.length; i++) {
            String a = addresses[i].trim();
            int colon = a.lastIndexOf(':');
            if (colon <= 0) {
                throw new IllegalArgumentException("participants: expected HOST:PORT, found " + a);
            }
            peers.put(i, new InetSocketAddress(a.substring(0, colon), parseInt("participants", a.substring(colon + 1))));
        }
        if (id < 0 || id >= peers.size()) {
            throw new IllegalArgumentException("id: " + id + " has no address in participants");
        }
        int port = p.getProperty("port") == null ? peers.get(id).getPort() : integer(p, "port");
        int group = p.getProperty("group") == null ? 1 : integer(p, "group");
        String passphrase = p.getProperty("groupKey.passphrase");
        String keyFile = p.getProperty("groupKey.file");
        if ((passphrase == null) == (keyFile == null)) {
            throw new IllegalArgumentException("groupKey: give exactly one of groupKey.passphrase and groupKey.file");
        }
        GroupKey key = passphrase != null ? GroupKey.fromPassphrase(passphrase)
                : GroupKey.of(Files.readAllBytes(Paths.get(keyFile)));
        double staleMs = p.getProperty("positions.staleMs") == null ? 500 : number("positions.staleMs",
                p.getProperty("positions.staleMs"));
        if (!(staleMs > 0)) {
            throw new IllegalArgumentException("positions.staleMs: must be positive, was " + staleMs);
        }
        List<Obstacle> boxes = new ArrayList<>();
        for (double[] box : numbers(p, "world.obstacles", 6)) {
            boxes.add(new BoxObstacle(new ItemPosition(box[0], box[1], box[2]), new ItemPosition(box[3], box[4], box[5])));
        }
        List<ItemPosition> inputs = new ArrayList<>();
        for (double[] xy : numbers(p, "inputs.waypoints", 2)) {
            inputs.add(ItemPosition.of(xy[0], xy[1]));
        }
        return new PhoneConfig(id, peers, port, group, key, required(p, "bluetooth"), integer(p, "positions.port"),
                required(p, "positions.name"), Math.round(staleMs * 1000), point(p, "world.min"), point(p, "world.max"),
                new Obstacles(boxes), inputs, required(p, "program"));
    }

    private static String required(Properties p, String key) {
        String value = p.getProperty(key);
        if (value == null || value.trim().isEmpty()) {
            throw new IllegalArgumentException(key + ": missing");
        }
        return value.trim();
    }

    private static int integer(Properties p, String key) {
        return parseInt(key, required(p, key));
    }

    private static int parseInt(String key, String text) {
        try {
            return Integer.parseInt(text.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key + ": expected an integer, found " + text);
        }
    }

    private static double number(String key, String text) {
        try {
            double v = Double.parseDouble(text.trim());
            if (Double.isNaN(v) || Double.isInfinite(v)) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key + ": expected a number, found " + text);
        }
    }

    private static ItemPosition point(Properties p, String key) {
        List<double[]> xyz = numbers(p, key, 3);
        if (xyz.size() != 1) {
            throw new IllegalArgumentException(key + ": expected x,y,z in millimetres");
        }
        return new ItemPosition(xyz.get(0)[0], xyz.get(0)[1], xyz.get(0)[2]);
    }

    /** Groups separated by ';' of {@code arity} numbers separated by ','. */
    private static List<double[]> numbers(Properties p, String key, int arity) {
        List<double[]> groups = new ArrayList<>();
        String text = p.getProperty(key);
        if (text == null || text.trim().isEmpty()) {
            return groups;
        }
        for (String group : text.split(";")) {
            String[] fields = group.split(",");
            if (fields.length != arity) {
                throw new IllegalArgumentException(key + ": expected groups of " + arity + " numbers, found '"
                        + group.trim() + "'");
            }
            double[] values = new double[arity];
            for (int i = 0; i < arity; i++) {
                values[i] = number(key, fields[i]);
            }
            groups.add(values);
        }
        return groups;
    }
}
