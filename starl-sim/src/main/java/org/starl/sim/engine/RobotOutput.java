package org.starl.sim.engine;

import java.io.Writer;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.PriorityQueue;
import java.util.function.LongSupplier;
import org.starl.runtime.trace.TraceWriter;

/**
 * What one robot wrote while it ran apart from the others for a window of virtual time: its
 * trace lines (it is the {@link Writer} under the robot's own {@link TraceWriter}) and its log
 * lines, each stamped with the robot's virtual time. {@link #merge} then writes every robot's
 * lines in the order of time, robot id and the robot's own order, whichever threads ran them,
 * so the trace of a run does not depend on how many threads ran it.
 *
 * <p>Used by one thread at a time: the robot's while it runs, the run's while it merges. The
 * robots of a run share one array of marks, indexed by robot id, in which each sets its own
 * entry when it writes: the merge then looks at the robots that wrote, not at every robot's
 * output (at 10,000 robots, looking at each output after every window was 6.5% of a patrol's
 * samples, nearly all of it for robots that had written nothing). Robots on different threads
 * set different entries, and the window's end orders their writes before the merge.
 */
final class RobotOutput extends Writer {
    /** Told the log lines, merged in the same order as the trace. */
    interface LogLines {
        void logged(int robot, long timeMicros, String text);
    }

    private final int robot;
    private final LongSupplier nowMicros;
    /** The run's marks, by robot id: set here when this robot writes, cleared by the merge. */
    private final boolean[] wroteInWindow;
    private final StringBuilder text = new StringBuilder();
    /** Where each complete line ends in {@link #text}, and its time. */
    private int[] lineEnds = new int[16];
    private long[] lineTimes = new long[16];
    private int lines;
    private final List<Log> logs = new ArrayList<>();

    private record Log(long timeMicros, String text) {
    }

    /** Robot {@code robot}'s output, stamped by {@code nowMicros}, marking {@code wroteInWindow[robot]} when written to. */
    RobotOutput(int robot, LongSupplier nowMicros, boolean[] wroteInWindow) {
        this.robot = robot;
        this.nowMicros = nowMicros;
        this.wroteInWindow = wroteInWindow;
    }

    @Override
    public void write(char[] chars, int offset, int length) {
        for (int i = offset; i < offset + length; i++) {
            append(chars[i]);
        }
    }

    @Override
    public Writer append(CharSequence chars) {
        int start = 0;
        for (int i = 0; i < chars.length(); i++) {
            if (chars.charAt(i) == '\n') {
                text.append(chars, start, i + 1);
                endLine();
                start = i + 1;
            }
        }
        text.append(chars, start, chars.length());
        return this;
    }

    @Override
    public Writer append(char c) {
        text.append(c);
        if (c == '\n') {
            endLine();
        }
        return this;
    }

    @Override
    public void write(String string) {
        append(string);
    }

    @Override
    public void flush() {
        // Lines wait for the merge: there is nothing to push on.
    }

    @Override
    public void close() {
        // The merge owns what was written.
    }

    private void endLine() {
        if (lines == lineEnds.length) {
            lineEnds = Arrays.copyOf(lineEnds, 2 * lines);
            lineTimes = Arrays.copyOf(lineTimes, 2 * lines);
        }
        lineEnds[lines] = text.length();
        lineTimes[lines] = nowMicros.getAsLong();
        lines++;
        wroteInWindow[robot] = true;
    }

    /** Keeps a log line of the robot's program for the merge. */
    void log(long timeMicros, String text) {
        logs.add(new Log(timeMicros, text));
        wroteInWindow[robot] = true;
    }

    /** Where a merge is in one robot's lines. */
    private static final class Cursor {
        final RobotOutput output;
        int next;

        Cursor(RobotOutput output) {
            this.output = output;
        }

        long time() {
            return output.lineTimes[next];
        }
    }

    /**
     * Writes every complete line of {@code outputs} (indexed by robot id, sharing
     * {@code wroteInWindow}) into {@code trace} in the order of time, robot id and each robot's
     * own order, tells {@code logs} the log lines in that order too, and empties them all.
     */
    static void merge(RobotOutput[] outputs, boolean[] wroteInWindow, TraceWriter trace, LogLines logLines) {
        int withLines = 0;
        int withLogs = 0;
        RobotOutput lastWithLines = null;
        RobotOutput lastWithLogs = null;
        List<RobotOutput> wrote = null;
        for (int id = 0; id < wroteInWindow.length; id++) {
            if (!wroteInWindow[id]) {
                continue;
            }
            wroteInWindow[id] = false;
            RobotOutput output = outputs[id];
            if (wrote == null) {
                wrote = new ArrayList<>();
            }
            wrote.add(output);
            if (output.lines > 0) {
                withLines++;
                lastWithLines = output;
            }
            if (!output.logs.isEmpty()) {
                withLogs++;
                lastWithLogs = output;
            }
        }
        // One robot's lines are in its own order, which is also that of time: written as they are.
        // A small team often has one robot, or none, with something to write in a window.
        if (withLines == 1) {
            lastWithLines.writeLines(trace);
        } else if (withLines > 1) {
            mergeLines(wrote, trace);
        }
        if (withLogs == 1) {
            lastWithLogs.tellLogs(logLines);
        } else if (withLogs > 1) {
            mergeLogs(wrote, logLines);
        }
    }

    private void writeLines(TraceWriter trace) {
        int from = 0;
        for (int line = 0; line < lines; line++) {
            trace.line(text, from, lineEnds[line]);
            from = lineEnds[line];
        }
        clearLines();
    }

    private void tellLogs(LogLines logLines) {
        for (Log log : logs) {
            logLines.logged(robot, log.timeMicros(), log.text());
        }
        logs.clear();
    }

    private static void mergeLines(List<RobotOutput> outputs, TraceWriter trace) {
        PriorityQueue<Cursor> heads = new PriorityQueue<>((a, b) -> {
            int byTime = Long.compare(a.time(), b.time());
            return byTime != 0 ? byTime : Integer.compare(a.output.robot, b.output.robot);
        });
        for (RobotOutput output : outputs) {
            if (output.lines > 0) {
                heads.add(new Cursor(output));
            }
        }
        while (!heads.isEmpty()) {
            Cursor head = heads.poll();
            RobotOutput output = head.output;
            int from = head.next == 0 ? 0 : output.lineEnds[head.next - 1];
            trace.line(output.text, from, output.lineEnds[head.next]);
            head.next++;
            if (head.next < output.lines) {
                heads.add(head);
            } else {
                output.clearLines();
            }
        }
    }

    private void clearLines() {
        // A line still being written (none, in practice: each event writes whole lines) stays.
        text.delete(0, lineEnds[lines - 1]);
        lines = 0;
    }

    private static void mergeLogs(List<RobotOutput> outputs, LogLines logLines) {
        List<StampedLog> all = new ArrayList<>();
        for (RobotOutput output : outputs) {
            for (int i = 0; i < output.logs.size(); i++) {
                Log log = output.logs.get(i);
                all.add(new StampedLog(log.timeMicros(), output.robot, i, log.text()));
            }
            output.logs.clear();
        }
        all.sort(StampedLog.ORDER);
        for (StampedLog log : all) {
            logLines.logged(log.robot(), log.timeMicros(), log.text());
        }
    }

    /** A log line with what orders it among every robot's. */
    private record StampedLog(long timeMicros, int robot, int order, String text) {
        static final Comparator<StampedLog> ORDER = Comparator.comparingLong(StampedLog::timeMicros)
                .thenComparingInt(StampedLog::robot).thenComparingInt(StampedLog::order);
    }
}
