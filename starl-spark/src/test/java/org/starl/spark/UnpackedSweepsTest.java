package org.starl.spark;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.starl.sweep.RunExecutor;
import org.starl.sweep.Sweep;
import org.starl.sweep.SweepBundle;
import org.starl.sweep.SweepLoader;

class UnpackedSweepsTest {
    @Test
    void theBundleAloneRunsTheSweepAndIsUnpackedOncePerJvm(@TempDir Path dir) throws Exception {
        Path repo = dir.resolve("repo");
        Sweep sweep = new SweepLoader().load(WallTourSweep.in(repo));
        List<Object> expected = new RunExecutor(sweep).run(sweep.runs().get(3), null).values();
        SweepBundle bundle = SweepBundle.of(sweep);
        deleteTree(repo);   // as on an executor, which has none of the submitter's files

        LoadedSweep loaded = UnpackedSweeps.of(bundle);
        List<Object> values = loaded.run(3).values();

        assertThat(loaded.sweep().file().startsWith(repo)).isFalse();
        assertThat(loaded.sweep().file()).exists();
        assertThat(loaded.sweep().runs()).hasSize(4);
        int wallS = sweep.schema().indexOf("wall_s");
        assertThat(values.subList(0, wallS)).isEqualTo(expected.subList(0, wallS));
        assertThat(UnpackedSweeps.of(SweepBundle.of(loaded.sweep()))).isSameAs(loaded);
    }

    private static void deleteTree(Path dir) throws IOException {
        try (Stream<Path> files = Files.walk(dir)) {
            for (Path file : files.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(file);
            }
        }
    }
}
