package org.starl.runtime.platform;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.starl.runtime.testplants.Unicycle;

class LinkSettingsTest {
    private static final Path CONFIG_DIR = Path.of("/etc/starl");

    private static LinkSettings settings(Object... keysAndValues) {
        Map<String, Object> values = new LinkedHashMap<>();
        for (int i = 0; i < keysAndValues.length; i += 2) {
            values.put((String) keysAndValues[i], keysAndValues[i + 1]);
        }
        return new LinkSettings(values, CONFIG_DIR);
    }

    private static void assertComplaint(Runnable read, String key, String message) {
        assertThatThrownBy(read::run).isInstanceOfSatisfying(LinkSettingsException.class, e -> {
            assertThat(e.key()).isEqualTo(key);
            assertThat(e.getMessage()).isEqualTo(message);
        });
    }

    @Test
    void valuesAreReadByTypeAndPathsResolvedAgainstTheConfig() {
        LinkSettings link = settings("device", "tty0", "baud", 57600, "where", "/dev/ttyUSB0");
        assertThat(link.requiredPath("device")).isEqualTo(Path.of("/etc/starl/tty0"));
        assertThat(link.requiredPath("where")).isEqualTo(Path.of("/dev/ttyUSB0"));
        assertThat(link.integer("baud")).isEqualTo(57600);
        assertThat(link.integer("absent")).isNull();
        assertThat(link.port("absent", 5556)).isEqualTo(5556);
        assertThat(link.keys()).containsExactly("device", "baud", "where");
    }

    @Test
    void everyComplaintNamesItsKey() {
        LinkSettings link = settings("baud", "fast", "device", 3, "atPort", 70000);
        assertComplaint(() -> link.integer("baud"), "baud", "expected an integer, found fast");
        assertComplaint(() -> link.text("device"), "device", "expected a string, found 3");
        assertComplaint(() -> link.requiredText("address"), "address", "missing");
        assertComplaint(() -> link.port("atPort", 1), "atPort", "a port is in 1..65535, was 70000");
        assertComplaint(() -> link.allowOnly("thing", "baud", "device"), "atPort",
                "not a setting of thing (it takes baud, device)");
    }

    @Test
    void aPlatformWithoutADriverSaysSo() {
        assertComplaint(() -> new Unicycle().link(settings()), "name",
                "starl run has no driver for test-unicycle robots");
    }
}
