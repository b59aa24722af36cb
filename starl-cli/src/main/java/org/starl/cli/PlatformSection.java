package org.starl.cli;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.starl.json.JsonFields;
import org.starl.runtime.platform.LinkSettings;
import org.starl.runtime.platform.LinkSettingsException;
import org.starl.runtime.platform.Platform;
import org.starl.runtime.platform.Platforms;
import org.starl.runtime.platform.RobotLink;

/**
 * The {@code platform} section of a robot config: the platform's {@code name}, and its other keys,
 * which the platform itself reads and checks ({@link Platform#link}), so a new platform brings its own.
 *
 * @param platform the platform named
 * @param link     how to reach the robot, as the platform checked it
 */
record PlatformSection(Platform platform, RobotLink.Opener link) {

    /** The section {@code platform} of {@code root}; relative paths in it are relative to {@code dir}. */
    static PlatformSection read(JsonFields<RobotConfigException> root, Path dir) throws RobotConfigException {
        JsonNode section = root.value("platform");
        if (!section.isObject()) {
            throw root.document().error("platform",
                    "expected an object with the platform's name and how to reach the robot");
        }
        JsonFields<RobotConfigException> fields = root.object("platform");
        String name = fields.string("name");
        Platform platform;
        try {
            platform = Platforms.named(name);
        } catch (IllegalArgumentException e) {
            throw root.document().error("platform.name", e.getMessage());
        }
        try {
            return new PlatformSection(platform, platform.link(new LinkSettings(linkValues(section), dir)));
        } catch (LinkSettingsException e) {
            throw root.document().error("platform." + e.key(), e.getMessage());
        }
    }

    /** The section's keys but its name, as the platform reads them. */
    private static Map<String, Object> linkValues(JsonNode section) {
        Map<String, Object> values = new LinkedHashMap<>();
        for (Map.Entry<String, JsonNode> field : section.properties()) {
            if (field.getKey().equals("name")) {
                continue;
            }
            JsonNode value = field.getValue();
            Object plain;
            if (value.isTextual()) {
                plain = value.asText();
            } else if (value.isIntegralNumber() && value.canConvertToInt()) {
                plain = value.intValue();
            } else if (value.isNumber()) {
                plain = value.doubleValue();
            } else if (value.isBoolean()) {
                plain = value.booleanValue();
            } else {
                plain = value.toString();
            }
            values.put(field.getKey(), value.isNull() ? null : plain);
        }
        return values;
    }
}
