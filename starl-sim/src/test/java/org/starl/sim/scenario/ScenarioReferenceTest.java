package org.starl.sim.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.lang.reflect.ParameterizedType;
import java.lang.reflect.RecordComponent;
import java.lang.reflect.Type;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * docs/reference/scenario.md and the loader agree: every key the loader reads (the fields of
 * the file's records, which Jackson reads strictly) has its row, and no row names a key the
 * loader would refuse.
 */
class ScenarioReferenceTest {
    private static final Path REFERENCE = Path.of("..", "docs", "reference", "scenario.md");
    private static final String OBSTACLE = "world.obstacles[]";
    private static final Pattern ROW_KEY = Pattern.compile("(?m)^\\| `([A-Za-z.\\[\\]]+)` \\|");

    @Test
    void everyKeyTheLoaderReadsIsDocumentedAndEveryDocumentedKeyIsRead() throws IOException {
        Set<String> read = new TreeSet<>();
        Set<String> leaves = new TreeSet<>();
        collect(ScenarioFile.class, "", read, leaves);
        String text = Files.readString(REFERENCE);
        String keys = section(text, "## Keys");
        String obstacles = section(text, "## Obstacles");

        Set<String> documented = new TreeSet<>();
        Matcher row = ROW_KEY.matcher(keys);
        while (row.find()) {
            documented.add(row.group(1));
        }

        assertThat(read).as("keys the loader reads").containsAll(documented);
        for (String leaf : leaves) {
            if (leaf.startsWith(OBSTACLE + ".")) {
                assertThat(obstacles).as("the obstacles' table names " + leaf)
                        .contains("`" + leaf.substring(OBSTACLE.length() + 1));
            } else {
                assertThat(documented).as("the keys' table").contains(leaf);
            }
        }
    }

    /** The paths of a record's components; lists of records as {@code name[]}, then their components. */
    private static void collect(Class<?> record, String prefix, Set<String> all, Set<String> leaves) {
        for (RecordComponent component : record.getRecordComponents()) {
            String path = prefix + component.getName();
            all.add(path);
            Class<?> type = component.getType();
            Class<?> element = type == List.class ? elementRecord(component.getGenericType()) : null;
            if (type.isRecord()) {
                collect(type, path + ".", all, leaves);
            } else if (element != null) {
                all.add(path + "[]");
                collect(element, path + "[].", all, leaves);
            } else {
                leaves.add(path);
            }
        }
    }

    private static Class<?> elementRecord(Type listType) {
        Type element = ((ParameterizedType) listType).getActualTypeArguments()[0];
        return element instanceof Class<?> c && c.isRecord() ? c : null;
    }

    private static String section(String text, String heading) {
        int start = text.indexOf("\n" + heading + "\n");
        assertThat(start).as(heading + " in " + REFERENCE).isNotNegative();
        int end = text.indexOf("\n## ", start + heading.length() + 2);
        return text.substring(start, end < 0 ? text.length() : end);
    }
}
