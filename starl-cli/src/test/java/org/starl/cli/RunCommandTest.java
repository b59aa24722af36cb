package org.starl.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.runtime.position.FixPlausibility;

/** Bad robot configs: each gives exit 65 and one line naming the file, the line and column, and the field. */
class RunCommandTest {
    @TempDir
    Path dir;
    private Path jar;
    private Path device;

    @BeforeEach
    void setUp() throws IOException {
        jar = RunEndToEndTest.compileRace(dir);
        // A regular file stands in for the device: the checks only need it to exist and be openable.
        device = Files.writeString(dir.resolve("fake-tty"), "");
    }

    private CliRun run(String json) throws IOException {
        Path config = Files.writeString(dir.resolve("robot.json"), json);
        return CliRun.of("run", jar.toString(), "--robot", config.toString());
    }

    private String good(String groupKey, String platform) {
        return """
                {"id": 0, "participants": ["127.0.0.1:17001", "127.0.0.1:17002"],
                 "groupKey": %s,
                 "platform": %s,
                 "positions": {"port": 19001, "name": "create0"},
                 "world": {"min": [0, 0, 0], "max": [4000, 3000, 0]}}
                """.formatted(groupKey, platform);
    }

    private String create(String devicePath) {
        return "{\"name\": \"irobot-create\", \"device\": \"" + devicePath + "\"}";
    }

    private void assertOneError(CliRun run, String... parts) {
        assertThat(run.exitCode()).as(run.err()).isEqualTo(StarlCommand.EXIT_BAD_INPUT);
        assertThat(run.err().trim().lines()).as(run.err()).hasSize(1);
        assertThat(run.err()).containsPattern("robot\\.json:\\d+:\\d+: ").contains(parts);
    }

    @Test
    void missingDevice() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}", create("/dev/no-such-tty"))),
                "platform.device: no such device /dev/no-such-tty");
    }

    @Test
    void unreadableKeyFile() throws IOException {
        Files.createDirectories(dir.resolve("keydir"));
        assertOneError(run(good("{\"file\": \"keydir\"}", create(device.toString()))), "groupKey.file: cannot read");
    }

    @Test
    void missingKeyFile() throws IOException {
        assertOneError(run(good("{\"file\": \"nokey.bin\"}", create(device.toString()))), "groupKey.file: no such file");
    }

    @Test
    void shortKeyFile() throws IOException {
        Files.write(dir.resolve("short.key"), new byte[4]);
        assertOneError(run(good("{\"file\": \"short.key\"}", create(device.toString()))), "groupKey.file:");
    }

    @Test
    void unknownPlatform() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}", "{\"name\": \"roomba\", \"device\": \"x\"}")),
                "platform.name: unknown platform 'roomba'", "irobot-create");
    }

    @Test
    void unknownKey() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}",
                "{\"name\": \"irobot-create\", \"device\": \"" + device + "\", \"speed\": 3}")),
                "platform.speed: not a setting of irobot-create (it takes device, baud)");
    }

    @Test
    void notJsonIsToldInOurWordsAtItsLineAndColumn() throws IOException {
        String json = "// my robot\n" + good("{\"passphrase\": \"secret\"}", create(device.toString()));
        CliRun run = run(json);
        assertOneError(run, "robot.json:1:1: invalid JSON: unexpected '/'");
        assertThat(run.err()).doesNotContain("ALLOW_COMMENTS").doesNotContain("Feature").doesNotContain("code 47");
    }

    @Test
    void wrongType() throws IOException {
        String json = good("{\"passphrase\": \"secret\"}", create(device.toString())).replace("\"id\": 0", "\"id\": \"zero\"");
        CliRun run = run(json);
        assertOneError(run, "robot.json:1:8: id: expected an integer, found \"zero\"");
        assertThat(run.err()).doesNotContain("Cannot").doesNotContain("`");
    }

    @Test
    void missingField() throws IOException {
        String json = good("{\"passphrase\": \"secret\"}", create(device.toString()))
                .replace("\"positions\": {\"port\": 19001, \"name\": \"create0\"},", "");
        assertOneError(run(json), "positions: missing");
    }

    @Test
    void bothKeyKinds() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\", \"file\": \"k\"}", create(device.toString()))),
                "groupKey: give exactly one of passphrase and file");
    }

    @Test
    void idWithoutAnAddress() throws IOException {
        String json = good("{\"passphrase\": \"secret\"}", create(device.toString())).replace("\"id\": 0", "\"id\": 5");
        assertOneError(run(json), "id: 5 has no address in participants");
    }

    @Test
    void badParticipantAddress() throws IOException {
        String json = good("{\"passphrase\": \"secret\"}", create(device.toString())).replace("127.0.0.1:17002", "nowhere");
        assertOneError(run(json), "participants[1]: expected HOST:PORT, found nowhere");
    }

    @Test
    void droneWithoutAnAddress() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}", "{\"name\": \"ardrone2\"}")),
                "platform.address: missing");
    }

    @Test
    void droneWithASerialDevice() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}",
                "{\"name\": \"ardrone2\", \"address\": \"127.0.0.1\", \"device\": \"" + device + "\"}")),
                "platform.device: not a setting of ardrone2 (it takes address, atPort, navdataPort)");
    }

    @Test
    void aPlatformSettingOfTheWrongType() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}",
                "{\"name\": \"irobot-create\", \"device\": \"" + device + "\", \"baud\": \"fast\"}")),
                "platform.baud: expected an integer, found fast");
    }

    @Test
    void aPlatformWithoutAName() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}", "{\"device\": \"" + device + "\"}")),
                "platform.name: missing");
    }

    @Test
    void droneWithABadPort() throws IOException {
        assertOneError(run(good("{\"passphrase\": \"secret\"}",
                "{\"name\": \"ardrone2\", \"address\": \"127.0.0.1\", \"atPort\": 70000}")),
                "platform.atPort: a port is in 1..65535, was 70000");
    }

    private String withPositions(String positions) {
        return good("{\"passphrase\": \"secret\"}", create(device.toString()))
                .replace("\"positions\": {\"port\": 19001, \"name\": \"create0\"},", "\"positions\": " + positions + ",");
    }

    @Test
    void aTeamThatDoesNotNameThisRobotAtItsId() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"team\": [\"create1\", \"create0\"]}")),
                "positions.team[0]: must be this robot's positions.name 'create0', was 'create1'");
    }

    @Test
    void aTeamOfTheWrongSize() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"team\": [\"create0\"]}")),
                "positions.team: names 1 robots, but the group has 2");
    }

    @Test
    void aTeamNamingARobotTwice() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"team\": [\"create0\", \"create0\"]}")),
                "positions.team[1]: names 'create0' twice");
    }

    @Test
    void aBodyRadiusThatIsNotPositive() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"bodyRadiusMm\": 0}")),
                "positions.bodyRadiusMm: must be a positive number of millimetres, was 0.0");
    }

    @Test
    void aSourceThatIsNotAnAddress() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", "
                + "\"sources\": [\"10.0.0.5\", \"tracker.lab\"]}")),
                "positions.sources[1]: 'tracker.lab' is not an IP address", "host names are not accepted");
    }

    @Test
    void aSourceWithABadPrefix() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"sources\": [\"10.0.0.0/40\"]}")),
                "positions.sources[0]: '10.0.0.0/40': the prefix after / must be a number 0..32, was 40");
    }

    @Test
    void noSourcesAtAll() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"sources\": []}")),
                "positions.sources: name at least one address", "leave the key out");
    }

    @Test
    void sourcesThatAreNotAList() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"sources\": \"10.0.0.5\"}")),
                "positions.sources: expected an array");
    }

    @Test
    void aSpeedLimitThatIsNotPositive() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"maxSpeedMmPerS\": 0}")),
                "positions.maxSpeedMmPerS: must be a positive number of mm/s, was 0.0");
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"otherMaxSpeedMmPerS\": -3}")),
                "positions.otherMaxSpeedMmPerS: must be a positive number of mm/s, was -3.0");
    }

    @Test
    void aNegativeJitter() throws IOException {
        assertOneError(run(withPositions("{\"port\": 19001, \"name\": \"create0\", \"jitterMm\": -1}")),
                "positions.jitterMm: must be a number of millimetres >= 0, was -1.0");
    }

    @Test
    void aBadStatusPeriodIsAUsageError() throws IOException {
        Path config = Files.writeString(dir.resolve("robot.json"), good("{\"passphrase\": \"secret\"}",
                create(device.toString())));
        CliRun run = CliRun.of("run", jar.toString(), "--robot", config.toString(), "--status-every", "-1");
        assertThat(run.exitCode()).isEqualTo(StarlCommand.EXIT_USAGE);
        assertThat(run.err()).contains("--status-every: expected seconds in 0..86400, was -1.0");
    }

    @Test
    void theFeedsDefaultsComeFromThePlatformAndTheKeysOverrideThem() throws Exception {
        Path config = Files.writeString(dir.resolve("robot.json"), good("{\"passphrase\": \"secret\"}",
                create(device.toString())));
        RobotConfig defaults = new RobotConfigLoader().load(config);
        assertThat(defaults.sources().acceptsAny()).isTrue();
        // The Create's top speed is 500 mm/s: twice that, 50 mm of jitter, fresh after staleMs.
        assertThat(defaults.robotFixes()).isEqualTo(new FixPlausibility(1000, 50, 500_000));
        assertThat(defaults.otherFixes()).isEqualTo(new FixPlausibility(3000, 50, 500_000));

        Files.writeString(config, withPositions("{\"port\": 19001, \"name\": \"create0\", \"staleMs\": 300, "
                + "\"sources\": [\"10.0.0.5\", \"10.1.0.0/16\", \"fd00::/8\"], \"maxSpeedMmPerS\": 700, "
                + "\"otherMaxSpeedMmPerS\": 2000, \"jitterMm\": 20}"));
        RobotConfig set = new RobotConfigLoader().load(config);
        assertThat(set.sources().ranges()).extracting(Object::toString)
                .containsExactly("10.0.0.5", "10.1.0.0/16", "fd00::/8");
        assertThat(set.sources().accepts(InetAddress.getByName("10.1.200.3"))).isTrue();
        assertThat(set.sources().accepts(InetAddress.getByName("10.0.0.6"))).isFalse();
        assertThat(set.robotFixes()).isEqualTo(new FixPlausibility(700, 20, 300_000));
        assertThat(set.otherFixes()).isEqualTo(new FixPlausibility(2000, 20, 300_000));
    }
}
