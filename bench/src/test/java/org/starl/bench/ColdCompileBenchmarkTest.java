package org.starl.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ColdCompileBenchmarkTest {

    @Test
    void itAlternatesVersionAndCompileAfterAnUntimedPairAndReportsTheMediansAndTheirRatio() {
        List<String> calls = new ArrayList<>();
        // --version takes 100 ms but for one slow run; a compile 140 ms but for one slow run.
        double[] versionMs = {999, 100, 100, 500, 100};
        double[] compileMs = {999, 140, 900, 140, 140};
        int[] next = {0, 0};
        ColdCompileBenchmark.Launcher fake = arguments -> {
            calls.add(arguments.get(0));
            boolean compile = arguments.get(0).equals("compile");
            int i = next[compile ? 1 : 0]++;
            return compile ? compileMs[i % compileMs.length] : versionMs[i % versionMs.length];
        };
        List<Benchmark.Figure> figures = new ColdCompileBenchmark(fake, Path.of("formation.starl")).run(1);

        int pairs = ColdCompileBenchmark.PAIRS_PER_ROUND;
        assertThat(calls).hasSize(2 * (pairs + 1));
        for (int i = 0; i < calls.size(); i++) {
            assertThat(calls.get(i)).as("call " + i).isEqualTo(i % 2 == 0 ? "--version" : "compile");
        }
        assertThat(figures).extracting(Benchmark.Figure::value).containsExactly(100.0, 140.0, 1.4);
        assertThat(figures.get(0).name()).contains("median of " + pairs);
    }

    @Test
    void roundsMultiplyThePairs() {
        int[] runs = {0};
        new ColdCompileBenchmark(arguments -> {
            runs[0]++;
            return 1;
        }, Path.of("f.starl")).run(3);
        assertThat(runs[0]).isEqualTo(2 * (3 * ColdCompileBenchmark.PAIRS_PER_ROUND + 1));
    }

    @Test
    void aCheckoutIsFoundOnlyFromItsCommandLineJarWithTheLauncherAndFormationBeside(@TempDir Path dir)
            throws IOException {
        Path jar = dir.resolve("starl-cli/target/starl.jar");
        Files.createDirectories(jar.getParent());
        Files.write(jar, new byte[] {1});
        assertThat(ColdCompileBenchmark.checkoutOf(jar)).as("no launcher yet").isEmpty();

        Path launcher = dir.resolve("bin/starl");
        Files.createDirectories(launcher.getParent());
        Files.writeString(launcher, "#!/bin/sh\n");
        Files.setPosixFilePermissions(launcher, PosixFilePermissions.fromString("rwxr-xr-x"));
        assertThat(ColdCompileBenchmark.checkoutOf(jar)).as("no formation yet").isEmpty();

        Path formation = dir.resolve("apps/formation/formation.starl");
        Files.createDirectories(formation.getParent());
        Files.writeString(formation, "x: Int = 0\n");
        assertThat(ColdCompileBenchmark.checkoutOf(jar)).contains(dir.toAbsolutePath());

        assertThat(ColdCompileBenchmark.checkoutOf(dir.resolve("bench/target/classes"))).isEmpty();
        assertThat(ColdCompileBenchmark.checkoutOf(dir.resolve("starl-cli/target/other.jar"))).isEmpty();
        assertThat(ColdCompileBenchmark.checkoutOf(null)).isEmpty();
    }

    @Test
    void outsideACheckoutsJarItSaysItCannotRunHere() {
        // Under the tests the benchmark runs from bench/target/classes, not a checkout's starl.jar.
        assertThatThrownBy(() -> new ColdCompileBenchmark().run(1))
                .isInstanceOf(Benchmark.CannotRunHere.class)
                .hasMessageContaining("bin/starl").hasMessageContaining("starl-cli/target/starl.jar");
    }
}
