package org.starl.platforms.android;

import java.net.InetSocketAddress;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.starl.json.JsonDocument;
import org.starl.json.JsonFields;
import org.starl.json.RobotSections;
import org.starl.json.StrictJson;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.net.GroupKey;

/**
 * A phone's robot config: a JSON file with the keys of ROBOT.json that a phone robot takes, read by
 * the same reader ({@link RobotSections}, {@link StrictJson}), and the Create's Bluetooth address
 * in place of a platform section (docs/deployment.md lists the keys). The world's obstacles are a
 * scenario's: boxes, polygons, balls and columns.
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

    private static final StrictJson<PhoneConfigException> JSON = new StrictJson<>(RobotSections.READ_LIMITS,
            PhoneConfigException::new);

    /** Reads {@code file}; a relative key file is relative to the file's folder. */
    public static PhoneConfig load(Path file) throws PhoneConfigException {
        String text = JSON.read(file, RobotSections.MAX_FILE_BYTES, "a phone config has at most %,d (1 MiB)");
        Path parent = file.toAbsolutePath().getParent();
        return parse(file, text, parent == null ? file.toAbsolutePath() : parent, null);
    }

    /**
     * The config {@code text}, named {@code file} in errors.
     *
     * @param keyDirectory where a relative {@code groupKey.file} is looked for
     * @param appProgram   the program of the app that reads the config, which the config may then
     *                     leave out but not contradict; null where the config must name it
     * @throws PhoneConfigException at the line and column of the value that is wrong, naming its key path
     */
    public static PhoneConfig parse(Path file, String text, Path keyDirectory, String appProgram)
            throws PhoneConfigException {
        JsonDocument<PhoneConfigException> document = JSON.document(file, text, "a phone config");
        JsonFields<PhoneConfigException> root = document.fields().only("id", "participants", "port", "group",
                "groupKey", "bluetooth", "positions", "world", "inputs", "program");
        int id = RobotSections.id(root);
        int group = RobotSections.group(root);
        GroupKey key = RobotSections.groupKey(root, keyDirectory);
        List<InetSocketAddress> participants = RobotSections.participants(root);
        if (participants == null) {
            throw document.error("participants", "missing");
        }
        Map<Integer, InetSocketAddress> peers = new TreeMap<>();
        for (int i = 0; i < participants.size(); i++) {
            peers.put(i, participants.get(i));
        }
        if (id >= peers.size()) {
            throw document.error("id", id + " has no address in participants (" + peers.size() + " given, ids 0.."
                    + (peers.size() - 1) + ")");
        }
        Integer givenPort = root.optionalInteger("port");
        int port = givenPort == null ? peers.get(id).getPort() : RobotSections.port(givenPort, "port", document);
        String bluetooth = root.string("bluetooth");
        JsonFields<PhoneConfigException> positions = root.object("positions").only("port", "name", "staleMs");
        int feedPort = RobotSections.feedPort(positions);
        String feedName = RobotSections.feedName(positions);
        long staleMicros = RobotSections.staleMicros(positions);
        RobotSections.World world = RobotSections.world(root);
        List<ItemPosition> inputs = RobotSections.waypoints(root);
        return new PhoneConfig(id, peers, port, group, key, bluetooth, feedPort, feedName, staleMicros, world.min(),
                world.max(), world.obstacles(), inputs, program(root, appProgram));
    }

    /** The config's {@code program}, or the app's where the config leaves it out; never another than the app's. */
    private static String program(JsonFields<PhoneConfigException> root, String appProgram)
            throws PhoneConfigException {
        String named = root.optionalString("program");
        if (appProgram == null) {
            return root.string("program");
        }
        if (named != null && !named.equals(appProgram)) {
            throw root.document().error("program", "this app runs " + appProgram + ", the config names " + named);
        }
        return appProgram;
    }
}
