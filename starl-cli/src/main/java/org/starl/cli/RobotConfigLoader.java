package org.starl.cli;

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
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.UdpConfig;

/**
 * Reads a robot config (docs/deployment.md) strictly, with the toolkit every JSON file of StarL is
 * read with ({@link StrictJson}): invalid JSON, an unknown key, a wrong type, a missing field, a
 * device or key file that cannot be opened, an unknown platform is one {@link RobotConfigException}
 * at the value's line and column, naming its key path. The keys a phone's config has too are read
 * by {@link RobotSections}, the platform's by {@link PlatformSection}, the feed's by
 * {@link FeedSection}; this class reads the file and the network. Relative paths are relative to the file.
 */
final class RobotConfigLoader {
    private static final StrictJson<RobotConfigException> JSON = new StrictJson<>(RobotSections.READ_LIMITS,
            RobotConfigException::new);

    RobotConfig load(Path file) throws RobotConfigException {
        String json = JSON.read(file, RobotSections.MAX_FILE_BYTES, "a robot config has at most %,d (1 MiB)");
        JsonDocument<RobotConfigException> document = JSON.document(file, json, "a robot config");
        Path parent = file.toAbsolutePath().getParent();
        Path dir = parent == null ? Path.of(".") : parent;
        JsonFields<RobotConfigException> root = document.fields().only("id", "participants", "multicast", "robots",
                "port", "group", "groupKey", "platform", "positions", "world", "inputs", "trace");
        int id = RobotSections.id(root);
        int groupId = RobotSections.group(root);
        GroupKey key = RobotSections.groupKey(root, dir);
        Network network = network(root, id);
        PlatformSection platform = PlatformSection.read(root, dir);
        FeedSection feed = FeedSection.read(root, id, network.robots(), platform.platform());
        RobotSections.World world = RobotSections.world(root);
        List<ItemPosition> inputs = RobotSections.waypoints(root);
        String trace = root.optionalString("trace");
        return new RobotConfig(id, network.robots(), network.udp(), groupId, key, platform.platform(),
                platform.link(), new InetSocketAddress(feed.port()), feed.name(), feed.staleMicros(), feed.team(),
                feed.bodyRadiusMm(), feed.sources(), feed.robotFixes(), feed.otherFixes(), world.min(), world.max(),
                world.obstacles(), inputs, trace == null ? null : RobotSections.resolve(dir, trace));
    }

    /** How many robots there are and how this one reaches them. */
    private record Network(int robots, UdpConfig udp) {
    }

    /** {@code participants} (with an optional {@code robots} to check) or {@code multicast} and {@code robots}. */
    private static Network network(JsonFields<RobotConfigException> root, int id) throws RobotConfigException {
        JsonDocument<RobotConfigException> document = root.document();
        if (root.has("participants") && root.has("multicast")) {
            throw document.error("multicast", "give either participants or multicast, not both");
        }
        Integer givenRobots = root.optionalInteger("robots");
        Integer givenPort = root.optionalInteger("port");
        List<InetSocketAddress> participants = RobotSections.participants(root);
        if (participants != null) {
            Map<Integer, InetSocketAddress> peers = new TreeMap<>();
            for (int i = 0; i < participants.size(); i++) {
                peers.put(i, participants.get(i));
            }
            int robots = peers.size();
            if (id >= robots) {
                throw document.error("id", id + " has no address in participants (" + robots + " given, ids 0.."
                        + (robots - 1) + ")");
            }
            if (givenRobots != null && givenRobots != robots) {
                throw document.error("robots", givenRobots + " disagrees with the " + robots + " participants");
            }
            int port = givenPort == null ? peers.get(id).getPort() : RobotSections.port(givenPort, "port", document);
            return new Network(robots, UdpConfig.unicast(id, new InetSocketAddress(port), peers));
        }
        if (root.has("multicast")) {
            InetSocketAddress group = RobotSections.address(root.string("multicast"), "multicast", document);
            if (!group.getAddress().isMulticastAddress()) {
                throw document.error("multicast", group.getAddress().getHostAddress() + " is not a multicast address");
            }
            int robots = root.integer("robots");
            if (robots < 1 || id >= robots) {
                throw document.error("robots", "must be more than the id " + id + ", was " + robots);
            }
            int port = givenPort == null ? group.getPort() : RobotSections.port(givenPort, "port", document);
            return new Network(robots, UdpConfig.multicast(id, new InetSocketAddress(port), group));
        }
        throw document.error("participants", "missing: give the participants' addresses or a multicast group");
    }
}
