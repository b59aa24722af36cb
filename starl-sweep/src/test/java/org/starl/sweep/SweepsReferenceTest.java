package org.starl.sweep;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;

/**
 * docs/sweeps.md against the code: its table of columns lists exactly the table's fixed
 * columns, in order and with their types, and its table of goal conditions exactly the keys a
 * goal takes; and both example sweeps load.
 */
class SweepsReferenceTest {
    private static final Path PAGE = SweepFixture.REPOSITORY.resolve("docs/sweeps.md");
    private static final Pattern ROW = Pattern.compile("(?m)^\\| `([a-z0-9_]+)`((?:, `[a-z0-9_]+`)*) \\| ([A-Z]+) \\|");

    @Test
    void theColumnsTableIsTheSchema() throws Exception {
        String page = Files.readString(PAGE);
        List<String> documented = new ArrayList<>();
        Matcher row = ROW.matcher(page);
        while (row.find()) {
            List<String> names = new ArrayList<>();
            names.add(row.group(1));
            Matcher more = Pattern.compile("`([a-z0-9_]+)`").matcher(row.group(2));
            while (more.find()) {
                names.add(more.group(1));
            }
            for (String name : names) {
                documented.add(name + " " + row.group(3));
            }
        }
        List<String> fixed = new ArrayList<>();
        for (Column column : new RowSchema(List.of()).columns()) {
            fixed.add(column.name() + " " + column.type().sql());
        }
        assertThat(documented).containsExactlyElementsOf(fixed);
    }

    @Test
    void theGoalTableNamesEveryConditionAGoalTakes() throws Exception {
        String page = Files.readString(PAGE);
        String table = page.substring(page.indexOf("| condition | holds when |"));
        table = table.substring(0, table.indexOf("\n\n"));
        List<String> documented = new ArrayList<>();
        Matcher key = Pattern.compile("(?m)^\\| `([A-Za-z]+)` \\|").matcher(table);
        while (key.find()) {
            documented.add(key.group(1));
        }
        List<String> keys = new ArrayList<>();
        for (var component : SweepFile.Goal.class.getRecordComponents()) {
            keys.add(component.getName());
        }
        assertThat(documented).containsExactlyElementsOf(keys);
    }

    @Test
    void theExampleSweepsLoad() throws Exception {
        Sweep tour = new SweepLoader().load(SweepFixture.REPOSITORY.resolve("examples/sweeps/wall-tour-seeds.json"));
        assertThat(tour.runs()).hasSize(40);
        Sweep portability = new SweepLoader().load(SweepFixture.REPOSITORY.resolve("examples/sweeps/portability.json"));
        assertThat(portability.runs()).hasSize(8 * 3 * 10 * 3);
        assertThat(portability.schema().parameterColumns()).extracting(Column::name)
                .containsExactly("team_name", "network_loss");
    }
}
