package org.starl.platforms.android.app;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.platforms.android.PhoneConfig;

/** The app's plain logic: permissions by API level, the config as text, the words of the status. */
class AppLogicTest {
    private static final String PROGRAM = "org.starl.apps.WaypointRace";

    @TempDir
    Path dir;

    @Test
    void asksForBluetoothFromApi31AndNotificationsFromApi33() {
        assertThat(new RuntimePermissions(26, name -> false).runtime()).isEmpty();
        assertThat(new RuntimePermissions(30, name -> false).mayStart()).isTrue();
        assertThat(new RuntimePermissions(31, name -> false).missing())
                .containsExactly(RuntimePermissions.BLUETOOTH_CONNECT);
        assertThat(new RuntimePermissions(33, name -> false).missing())
                .containsExactly(RuntimePermissions.BLUETOOTH_CONNECT, RuntimePermissions.POST_NOTIFICATIONS);
        assertThat(new RuntimePermissions(34, name -> false).mayStart()).isFalse();
        assertThat(new RuntimePermissions(34, name -> false).explanation()).contains("cannot start")
                .contains("Nearby devices").contains("Notifications are off");
    }

    @Test
    void theRobotStartsWithoutNotificationsButNotWithoutBluetooth() {
        RuntimePermissions bluetoothOnly = new RuntimePermissions(34,
                Set.of(RuntimePermissions.BLUETOOTH_CONNECT)::contains);
        assertThat(bluetoothOnly.mayStart()).isTrue();
        assertThat(bluetoothOnly.missing()).containsExactly(RuntimePermissions.POST_NOTIFICATIONS);
        assertThat(bluetoothOnly.explanation()).doesNotContain("cannot start").contains("task manager");
        RuntimePermissions all = new RuntimePermissions(35, name -> true);
        assertThat(all.missing()).isEmpty();
        assertThat(all.explanation()).isEmpty();
    }

    @Test
    void theConfigMayLeaveTheProgramOutButNotNameAnother() throws Exception {
        String text = ConfigTemplate.text(PROGRAM);
        assertThat(ConfigText.parse(text, PROGRAM, dir.toFile()).program()).isEqualTo(PROGRAM);
        String without = text.replace(",\n  \"program\": \"" + PROGRAM + "\"", "");
        assertThat(without).doesNotContain("program");
        assertThat(ConfigText.parse(without, PROGRAM, dir.toFile()).program()).isEqualTo(PROGRAM);
        String another = without.replace("\"id\": 0,", "\"id\": 0, \"program\": \"org.starl.apps.Patrol\",");
        assertThatThrownBy(() -> ConfigText.parse(another, PROGRAM, dir.toFile()))
                .isInstanceOf(ConfigText.BadConfig.class)
                .hasMessage("config:2:23: program: this app runs org.starl.apps.WaypointRace, the config names "
                        + "org.starl.apps.Patrol");
    }

    @Test
    void aBadConfigNamesTheKey() {
        String text = ConfigTemplate.text(PROGRAM);
        assertThatThrownBy(() -> ConfigText.parse(text.replace("\"port\": 9001", "\"port\": \"nine\""), PROGRAM,
                dir.toFile())).hasMessage("config:6:25: positions.port: expected an integer, found \"nine\"");
        assertThatThrownBy(() -> ConfigText.parse(text.replace("\"id\": 0,", "\"id\": 0, \"colour\": \"red\","),
                PROGRAM, dir.toFile())).hasMessageStartingWith("config:2:12: unknown key 'colour'");
        assertThatThrownBy(() -> ConfigText.parse(text.replace("{\"passphrase\": \"the lab's secret\"}",
                "{\"file\": \"lab.key\"}"), PROGRAM, dir.toFile()))
                .hasMessage("config:4:24: groupKey.file: no such file " + new File(dir.toFile(), "lab.key"));
    }

    @Test
    void aRelativeKeyFileIsTheAppsOwn() throws Exception {
        Files.write(dir.resolve("lab.key"), new byte[32]);
        String text = ConfigTemplate.text(PROGRAM).replace("{\"passphrase\": \"the lab's secret\"}",
                "{\"file\": \"lab.key\"}");
        PhoneConfig config = ConfigText.parse(text, PROGRAM, dir.toFile());
        assertThat(config.key()).isNotNull();
    }

    @Test
    void theNotificationTellsFixAgeFlagsPeersAndTheLastLine() {
        RobotStatus running = new RobotStatus(RobotStatus.State.RUNNING, 2, 40, 500, true, false, false, 1, 2,
                "first position fix: the program starts");
        assertThat(StatusText.title(running)).isEqualTo("Robot 2: running");
        assertThat(StatusText.lines(running)).containsExactly("position: fix 40 ms ago", "flags: active",
                "peers heard: 1 of 2", "last: first position fix: the program starts");
        RobotStatus holding = new RobotStatus(RobotStatus.State.HOLDING, 2, 12_500, 500, false, true, true, 0, 2,
                "no position fix: holding the robot");
        assertThat(StatusText.title(holding)).isEqualTo("Robot 2: holding (no position fix)");
        assertThat(StatusText.lines(holding)).startsWith("position: fix 12 s ago (stale)", "flags: done, failed",
                "peers heard: 0 of 2");
        assertThat(holding.live()).isTrue();
        assertThat(StatusText.text(RobotStatus.STOPPED)).isEmpty();
        assertThat(StatusText.title(RobotStatus.STOPPED)).isEqualTo("Robot: stopped");
        assertThat(RobotStatus.STOPPED.live()).isFalse();
    }

    @Test
    void theManifestsNamesAreTheAppsClasses() throws Exception {
        assertThat(android.app.Activity.class.isAssignableFrom(Class.forName(AppComponents.ACTIVITY))).isTrue();
        assertThat(android.app.Service.class.isAssignableFrom(Class.forName(AppComponents.SERVICE))).isTrue();
        assertThat(android.content.ContentProvider.class.isAssignableFrom(Class.forName(AppComponents.PROVIDER)))
                .isTrue();
        assertThat(AppComponents.traceAuthority("org.starl.apps.waypointrace"))
                .isEqualTo("org.starl.apps.waypointrace.traces");
    }
}
