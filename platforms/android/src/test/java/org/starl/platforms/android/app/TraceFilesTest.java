package org.starl.platforms.android.app;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import android.provider.OpenableColumns;
import java.io.File;
import java.io.FileNotFoundException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * What the trace provider serves: the trace files of the app's folder named by a content URI's
 * path, with their name and size, read-only; nothing else of the folder and nothing outside it.
 */
class TraceFilesTest {
    private static final String TRACE = "{\"ev\":\"meta\",\"format\":\"starl-trace/1\"}\n";

    @TempDir
    Path root;
    Path folder;
    TraceFiles traces;

    @BeforeEach
    void aFolderWithATraceTheConfigAndAFileBeside() throws Exception {
        folder = Files.createDirectories(root.resolve("files"));
        traces = new TraceFiles(folder.toFile());
        Files.writeString(folder.resolve("robot0.jsonl"), TRACE);
        Files.writeString(folder.resolve("robot0.previous.jsonl"), TRACE + TRACE);
        Files.writeString(folder.resolve("robot.json"), "{\"groupKey\": {\"passphrase\": \"the lab's secret\"}}\n");
        Files.writeString(root.resolve("robot9.jsonl"), TRACE);
    }

    @Test
    void aRunsTraceAndTheOneBeforeAreNamedByTheirUriPath() throws Exception {
        assertThat(traces.current(0)).isEqualTo(folder.resolve("robot0.jsonl").toFile());
        assertThat(traces.previous(0)).isEqualTo(folder.resolve("robot0.previous.jsonl").toFile());
        assertThat(traces.uriPath(traces.current(0))).isEqualTo("/robot0.jsonl");
        assertThat(traces.file("/robot0.jsonl")).isEqualTo(traces.current(0));
        assertThat(traces.file(traces.uriPath(traces.previous(0)))).isEqualTo(traces.previous(0));
        assertThat(TraceFiles.displayName(traces.current(0))).isEqualTo("robot0.jsonl");
        assertThat(TraceFiles.sizeBytes(traces.previous(0))).isEqualTo(2L * TRACE.getBytes(StandardCharsets.UTF_8).length);
        assertThat(TraceFiles.mimeType("/robot0.jsonl")).isEqualTo("application/x-ndjson");
    }

    @Test
    void aPathOutOfTheFolderOrToAnythingButATraceIsRefused() {
        for (String path : new String[] {"/../robot9.jsonl", "/..", "/.", "/", "", "robot0.jsonl", "//robot0.jsonl",
                "/./robot0.jsonl", "/robot0.jsonl/..", "/sub/robot0.jsonl", "/robot.json", "/.robot0.jsonl",
                "/robot0.jsonl.properties", "/%2e%2e/robot9.jsonl", "/robot0.jsonl\u0000"}) {
            assertThatThrownBy(() -> traces.file(path)).as(path).isInstanceOf(FileNotFoundException.class)
                    .hasMessageStartingWith("not a trace of this app: " + path + " (only robotID.jsonl and "
                            + "robotID.previous.jsonl of " + folder + " are shared)");
            assertThat(TraceFiles.mimeType(path)).as(path).isNull();
        }
        assertThatThrownBy(() -> traces.file(null)).isInstanceOf(FileNotFoundException.class);
        assertThat(TraceFiles.mimeType(null)).isNull();
    }

    @Test
    void aTraceNameThatLeadsOutOfTheFolderIsRefused() throws Exception {
        Files.createSymbolicLink(folder.resolve("robot9.jsonl"), root.resolve("robot9.jsonl"));
        assertThatThrownBy(() -> traces.file("/robot9.jsonl")).isInstanceOf(FileNotFoundException.class)
                .hasMessage("not a trace of this app: robot9.jsonl leads out of " + folder);
        Files.createDirectories(folder.resolve("robot8.jsonl"));
        assertThatThrownBy(() -> traces.file("/robot8.jsonl")).isInstanceOf(FileNotFoundException.class)
                .hasMessage("no trace robot8.jsonl in " + folder);
    }

    @Test
    void aTraceNotYetWrittenIsNotFound() {
        assertThatThrownBy(() -> traces.file("/robot1.jsonl")).isInstanceOf(FileNotFoundException.class)
                .hasMessage("no trace robot1.jsonl in " + folder);
    }

    @Test
    void onlyTheFoldersOwnTracesGetAUri() {
        assertThatThrownBy(() -> traces.uriPath(root.resolve("robot9.jsonl").toFile()))
                .isInstanceOf(FileNotFoundException.class).hasMessage(root.resolve("robot9.jsonl") + " is not a trace of "
                        + folder);
        assertThatThrownBy(() -> traces.uriPath(folder.resolve("robot.json").toFile()))
                .isInstanceOf(FileNotFoundException.class);
    }

    @Test
    void theQueryAnswersTheNameAndSizeItIsAskedFor() {
        assertThat(TraceFiles.DISPLAY_NAME).isEqualTo(OpenableColumns.DISPLAY_NAME);
        assertThat(TraceFiles.SIZE).isEqualTo(OpenableColumns.SIZE);
        File trace = traces.current(0);
        long size = TRACE.getBytes(StandardCharsets.UTF_8).length;
        String[] all = TraceFiles.columns(null);
        assertThat(all).containsExactly("_display_name", "_size");
        assertThat(TraceFiles.row(all, trace)).containsExactly("robot0.jsonl", size);
        String[] asked = TraceFiles.columns(new String[] {"_size", "_data", "mime_type", "_display_name"});
        assertThat(asked).containsExactly("_size", "_display_name");
        assertThat(TraceFiles.row(asked, trace)).containsExactly(size, "robot0.jsonl");
        assertThat(TraceFiles.columns(new String[] {"_data"})).isEmpty();
    }

    @Test
    void theTracesOpenForReadingOnly() throws Exception {
        TraceFiles.checkReadOnly("r");
        for (String mode : new String[] {"w", "wt", "wa", "rw", "rwt", ""}) {
            assertThatThrownBy(() -> TraceFiles.checkReadOnly(mode)).as(mode).isInstanceOf(FileNotFoundException.class)
                    .hasMessage("the traces are shared read-only, not opened with mode '" + mode + "'");
        }
    }

    @Test
    void theLastRunIsTheTraceWrittenLastOfAnyRobot() throws Exception {
        File robot1 = folder.resolve("robot1.jsonl").toFile();
        Files.writeString(robot1.toPath(), TRACE);
        assertThat(traces.current(0).setLastModified(1_000_000_000_000L)).isTrue();
        assertThat(robot1.setLastModified(1_000_000_060_000L)).isTrue();
        assertThat(traces.previous(0).setLastModified(1_000_000_120_000L)).isTrue();
        assertThat(traces.lastRun()).as("a previous run's trace is not the last run").isEqualTo(robot1);
        assertThat(new TraceFiles(root.resolve("none").toFile()).lastRun()).isNull();
        assertThat(new TraceFiles(Files.createDirectories(root.resolve("empty")).toFile()).lastRun()).isNull();
    }
}
