package org.starl.sim.view;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.geom.ItemPosition;
import org.starl.runtime.trace.TraceWriter;
import org.starl.sim.CrowdedRace;
import org.starl.sim.apps.AppLoader;
import org.starl.sim.apps.StarlSources;
import org.starl.sim.engine.Simulation;
import org.starl.sim.scenario.Scenario;
import org.starl.sim.scenario.ScenarioLoader;
import org.starl.sim.trace.RecordedRun;

/**
 * The contact mark: drawn round a robot for half a second after a {@code contact} event of a
 * replay and nowhere else; judged live from the true positions; and, on a real run, shown at
 * every contact the simulator reports.
 */
class ContactMarkTest {
    private static final Path APP = Path.of("..", "apps", "reach-avoid-tour", "tour.starl").toAbsolutePath().normalize();
    private static final int SIZE = 600;

    /** Robot 0 drives to the left wall and touches it at 2 s; robot 1 stands still, and the two touch at 4 s. */
    private static final String TRACE = """
            {"ev":"meta","format":"starl-trace/1","scenario":"contacts","seed":1,"robots":[{"id":0,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2},{"id":1,"platform":"irobot-create","qdMm":50,"dtS":1,"radiusMm":165,"dims":2}]}
            {"ev":"world","t":0,"min":[0,0,0],"max":[3000,3000,3000],"obstacles":[],"waypoints":[]}
            {"ev":"pos","t":0,"robot":0,"x":800,"y":1500,"z":0,"yaw":3.14}
            {"ev":"pos","t":0,"robot":1,"x":2000,"y":1500,"z":0,"yaw":0}
            {"ev":"pos","t":1,"robot":0,"x":400,"y":1500,"z":0,"yaw":3.14}
            {"ev":"pos","t":2,"robot":0,"x":168,"y":1500,"z":0,"yaw":3.14}
            {"ev":"contact","t":2,"robot":0,"with":"wall"}
            {"ev":"pos","t":3,"robot":0,"x":1200,"y":1500,"z":0,"yaw":0}
            {"ev":"pos","t":4,"robot":0,"x":1668,"y":1500,"z":0,"yaw":0}
            {"ev":"contact","t":4,"robot":0,"with":"robot 1"}
            {"ev":"contact","t":4,"robot":1,"with":"robot 0"}
            {"ev":"end","t":6,"reason":"until"}
            """;

    @TempDir
    Path dir;

    private RecordedRun replay() throws Exception {
        Path file = dir.resolve("contacts.jsonl");
        Files.writeString(file, TRACE);
        return RecordedRun.read(file);
    }

    @Test
    void aReplayMarksTheRobotForHalfASecondAfterItsContactAndNoOtherOne() throws Exception {
        RecordedRun run = replay();
        assertThat(run.robots().get(0).contacts()).containsExactly(new RecordedRun.Contact(2, "wall"),
                new RecordedRun.Contact(4, "robot 1"));
        for (double t : new double[] {1.9, 2.6, 3.5}) {
            assertThat(contactPixels(run, t, -1)).as("contact colour anywhere at %s s", t).isZero();
        }
        for (double t : new double[] {2.0, 2.3, 2.5}) {
            BufferedImage image = Replays.render(run, t, SIZE, SIZE);
            assertThat(contactPixels(image, run, t, 0)).as("contact colour round robot 0 at %s s", t).isGreaterThan(100);
            assertThat(contactPixels(image, run, t, -1)).as("contact colour elsewhere at %s s", t)
                    .isEqualTo(contactPixels(image, run, t, 0));
            assertThat(ReplayRun.frameAt(run, t, "").robots().get(0).variables()).containsEntry("contact", "wall");
        }
        BufferedImage both = Replays.render(run, 4.2, SIZE, SIZE);
        assertThat(contactPixels(both, run, 4.2, 0)).isGreaterThan(100);
        assertThat(contactPixels(both, run, 4.2, 1)).isGreaterThan(100);
        assertThat(ReplayRun.frameAt(run, 4.2, "").robots()).extracting(Snapshot.Robot::contactWith)
                .containsExactly("robot 1", "robot 0");
        javax.imageio.ImageIO.write(Replays.render(run, 2.1, SIZE, SIZE), "png", dir.resolve("wall.png").toFile());
    }

    /** Pixels of exactly the mark's colour: near robot {@code robot}'s drawing, or anywhere if it is -1. */
    private static int contactPixels(RecordedRun run, double t, int robot) {
        return contactPixels(Replays.render(run, t, SIZE, SIZE), run, t, robot);
    }

    private static int contactPixels(BufferedImage image, RecordedRun run, double t, int robot) {
        Viewport viewport = new Viewport();
        viewport.fitOnce(run.worldMin(), run.worldMax(), SIZE, SIZE);
        Snapshot.Robot at = robot < 0 ? null : ReplayRun.frameAt(run, t, "").robots().get(robot);
        Point2D.Double centre = at == null ? null : viewport.toScreen(at.x(), at.y());
        double reachPx = at == null ? 0 : at.radiusMm() * viewport.scale() * 1.6 + 12;
        int count = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                boolean near = centre == null || Math.hypot(x - centre.x, y - centre.y) <= reachPx;
                if (near && (image.getRGB(x, y) & 0xffffff) == (WorldPainter.CONTACT.getRGB() & 0xffffff)) {
                    count++;
                }
            }
        }
        return count;
    }

    private Scenario scenario(boolean robotContact) throws Exception {
        Path file = dir.resolve("live.json");
        Files.writeString(file, """
                {"name": "live", "app": "%s",
                 "world": {"min": [0, 0, 0], "max": [5000, 3000, 3000], "robotContact": %s,
                           "obstacles": [{"type": "box", "min": [2300, 0, 0], "max": [2700, 2000, 3000]}]},
                 "robots": [{"platform": "irobot-create", "start": [1000, 500, 0]},
                            {"platform": "irobot-create", "start": [1000, 1500, 0]},
                            {"platform": "ardrone2", "start": [4000, 2500, 0]}]}
                """.formatted(APP.toString().replace("\\", "\\\\"), robotContact));
        return new ScenarioLoader().load(file);
    }

    @Test
    void liveContactIsWithinOnePhysicsStepOfAWallAnObstacleOrARobot() throws Exception {
        LiveContacts contacts = new LiveContacts(scenario(true));
        // A Create (radius 165 mm, 500 mm/s) is within one 10 ms step, 5 mm, plus 1 mm of what it touches.
        contacts.observe(1, new ItemPosition[] {new ItemPosition(170, 500, 0), new ItemPosition(1000, 1500, 0),
            new ItemPosition(4000, 2500, 1000)});
        assertThat(contacts.contactWith(0, 1)).isEqualTo("wall");
        assertThat(contacts.contactWith(1, 1)).isNull();
        assertThat(contacts.contactWith(2, 1)).isNull();

        contacts.observe(2, new ItemPosition[] {new ItemPosition(172, 500, 0), new ItemPosition(2130, 1000, 0),
            new ItemPosition(4000, 2500, 1000)});
        assertThat(contacts.contactWith(0, 2)).as("7 mm from the wall").isNull();
        assertThat(contacts.contactWith(1, 2)).as("5 mm from the box").isEqualTo("obstacle");

        // Two Creates 4 mm apart touch; a drone a metre above a Create does not.
        contacts.observe(3, new ItemPosition[] {new ItemPosition(1000, 1000, 0), new ItemPosition(1334, 1000, 0),
            new ItemPosition(1000, 1000, 1000)});
        assertThat(contacts.contactWith(0, 3)).isEqualTo("robot 1");
        assertThat(contacts.contactWith(1, 3)).isEqualTo("robot 0");
        assertThat(contacts.contactWith(2, 3)).isNull();

        // Apart again: the mark stays half a second, then goes.
        ItemPosition[] apart = {new ItemPosition(1000, 1000, 0), new ItemPosition(2000, 1000, 0),
            new ItemPosition(4000, 2500, 1000)};
        contacts.observe(3.4, apart);
        assertThat(contacts.contactWith(0, 3.4)).isEqualTo("robot 1");
        contacts.observe(3.6, apart);
        assertThat(contacts.contactWith(0, 3.6)).isNull();
        assertThat(contacts.contactWith(1, 3.6)).isNull();
    }

    @Test
    void withoutRobotContactRobotsThatMeetAreNotMarked() throws Exception {
        LiveContacts contacts = new LiveContacts(scenario(false));
        contacts.observe(1, new ItemPosition[] {new ItemPosition(1000, 1000, 0), new ItemPosition(1100, 1000, 0),
            new ItemPosition(4000, 2500, 1000)});
        assertThat(contacts.contactWith(0, 1)).isNull();
        assertThat(contacts.contactWith(1, 1)).isNull();
    }

    @Test
    void theLiveViewMarksEveryContactTheSimulatorReportsOnTheRace() throws Exception {
        Scenario scenario = new ScenarioLoader().load(CrowdedRace.write(dir));
        AppLoader apps = new AppLoader(new StarlSources());
        for (Scenario.RobotSpec robot : scenario.robots()) {
            apps.load(robot.app());
        }
        LiveRun live = new LiveRun(scenario, Double.POSITIVE_INFINITY);
        // Per slice (hundredths of a second), what each robot's mark says in the picture of that moment.
        Map<Long, List<String>> marks = new TreeMap<>();
        Simulation.Observer observer = run -> {
            live.afterSlice(run);
            List<String> now = new ArrayList<>();
            for (Snapshot.Robot robot : live.snapshot(run).robots()) {
                now.add(robot.contactWith());
            }
            marks.put(Math.round(run.nowS() * 100), now);
        };
        Path file = dir.resolve("race.jsonl");
        try (BufferedWriter out = Files.newBufferedWriter(file, StandardCharsets.UTF_8);
             TraceWriter writer = new TraceWriter(out)) {
            new Simulation(scenario, apps.loaded(), scenario.seed(), 12, writer, observer).run();
        }
        RecordedRun run = RecordedRun.read(file);
        int contacts = 0;
        for (RecordedRun.Robot robot : run.robots()) {
            for (RecordedRun.Contact contact : robot.contacts()) {
                contacts++;
                assertThat(marks.get(Math.round(contact.t() * 100)).get(robot.id()))
                        .as("robot %d's mark at its contact with %s at %s s", robot.id(), contact.with(), contact.t())
                        .isNotNull();
            }
        }
        assertThat(contacts).as("contacts in the race's first 12 s").isGreaterThan(10);
        // Robot 1 touches nothing in that time, and is never marked.
        assertThat(run.robots().get(1).contacts()).isEmpty();
        assertThat(marks.values()).allSatisfy(now -> assertThat(now.get(1)).isNull());
    }
}
