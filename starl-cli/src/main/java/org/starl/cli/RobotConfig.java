package org.starl.cli;

import java.net.InetSocketAddress;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.geom.Obstacles;
import org.starl.runtime.net.GroupKey;
import org.starl.runtime.net.UdpConfig;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.RobotLink;
import org.starl.runtime.position.FixPlausibility;
import org.starl.runtime.position.SourceFilter;

/**
 * A checked robot config: everything {@code starl run} needs to drive one robot.
 *
 * @param id          this robot's participant id
 * @param robots      how many robots take part
 * @param udp         how the shared memory reaches the others
 * @param groupId     the group's id in every frame
 * @param key         the group key
 * @param platform    the platform
 * @param link        how to reach the robot, as the platform checked it from its section of the config
 * @param feed        where the position feed's datagrams arrive
 * @param feedName    this robot's name in the position feed
 * @param staleMicros how old the last fix may be before the robot stops
 * @param team        the feed name of each robot of the team, with its id (may be empty)
 * @param bodyRadiusMm the radius assumed for the other bodies of the feed, mm
 * @param sources     the senders whose position datagrams are believed
 * @param robotFixes  how far this robot and the team's robots can move between fixes
 * @param otherFixes  how far any other body of the feed can move between fixes
 * @param worldMin    the world's lower corner
 * @param worldMax    the world's upper corner
 * @param obstacles   the known obstacles
 * @param inputs      the program's input way-points
 * @param trace       where the trace goes, or null
 */
record RobotConfig(int id, int robots, UdpConfig udp, int groupId, GroupKey key, Platform platform,
                   RobotLink.Opener link, InetSocketAddress feed, String feedName, long staleMicros,
                   Map<String, Integer> team, double bodyRadiusMm, SourceFilter sources,
                   FixPlausibility robotFixes, FixPlausibility otherFixes, ItemPosition worldMin,
                   ItemPosition worldMax, Obstacles obstacles, List<ItemPosition> inputs, Path trace) {
}
