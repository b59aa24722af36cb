package org.starl.platforms.android;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.StringReader;
import java.util.Properties;
import org.junit.jupiter.api.Test;
import org.starl.runtime.geom.ItemPosition;

class PhoneConfigTest {
    static final String GOOD = """
            id=1
            participants=127.0.0.1:7001, 127.0.0.1:7002
            groupKey.passphrase=lab key
            bluetooth=00:06:66:4A:1B:2C
            positions.port=9002
            positions.name=create1
            world.min=0,0,0
            world.max=4000,3000,0
            world.obstacles=2800,0,0,3000,800,3000
            inputs.waypoints=1000,1000;2000,1500
            program=org.starl.apps.WaypointRace
            """;

    static Properties properties(String text) throws IOException {
        Properties p = new Properties();
        p.load(new StringReader(text));
        return p;
    }

    @Test
    void readsEveryKey() throws IOException {
        PhoneConfig config = PhoneConfig.parse(properties(GOOD));
        assertThat(config.id()).isEqualTo(1);
        assertThat(config.peers()).hasSize(2);
        assertThat(config.port()).isEqualTo(7002);
        assertThat(config.staleMicros()).isEqualTo(500_000);
        assertThat(config.inputs()).containsExactly(ItemPosition.of(1000, 1000), ItemPosition.of(2000, 1500));
        assertThat(config.obstacles().items()).hasSize(1);
        assertThat(config.bluetooth()).isEqualTo("00:06:66:4A:1B:2C");
    }

    @Test
    void namesTheBadKey() {
        assertThatThrownBy(() -> PhoneConfig.parse(properties(GOOD + "colour=red\n")))
                .hasMessageContaining("unknown key 'colour'");
        assertThatThrownBy(() -> PhoneConfig.parse(properties(GOOD.replace("bluetooth=00:06:66:4A:1B:2C\n", ""))))
                .hasMessage("bluetooth: missing");
        assertThatThrownBy(() -> PhoneConfig.parse(properties(GOOD.replace("positions.port=9002", "positions.port=x"))))
                .hasMessage("positions.port: expected an integer, found x");
        assertThatThrownBy(() -> PhoneConfig.parse(properties(GOOD.replace("1000,1000;", "1000;"))))
                .hasMessageContaining("inputs.waypoints: expected groups of 2 numbers");
    }
}
