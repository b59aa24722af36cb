package org.starl.sweep.report;

import java.util.ArrayList;
import java.util.List;

/**
 * A Markdown pipe table whose columns are padded to one width, so that it reads as a table in
 * plain text too; numbers are aligned right.
 */
final class MarkdownTable {
    private final List<String> header;
    private final boolean[] right;
    private final List<List<String>> rows = new ArrayList<>();

    /** A table with these column names; {@code right[i]} aligns column i to the right. */
    MarkdownTable(List<String> header, boolean[] right) {
        if (header.size() != right.length) {
            throw new IllegalArgumentException(header.size() + " names for " + right.length + " alignments");
        }
        this.header = header.stream().map(MarkdownTable::cell).toList();
        this.right = right.clone();
    }

    void add(List<String> row) {
        if (row.size() != header.size()) {
            throw new IllegalArgumentException(row.size() + " cells for " + header.size() + " columns");
        }
        rows.add(row.stream().map(MarkdownTable::cell).toList());
    }

    /** The table, each line ending in a newline. */
    String render() {
        int[] widths = new int[header.size()];
        for (int c = 0; c < widths.length; c++) {
            widths[c] = Math.max(3, header.get(c).length());
            for (List<String> row : rows) {
                widths[c] = Math.max(widths[c], row.get(c).length());
            }
        }
        StringBuilder text = new StringBuilder();
        line(text, header, widths);
        text.append('|');
        for (int c = 0; c < widths.length; c++) {
            text.append(right[c] ? " " + "-".repeat(widths[c] - 1) + ":" : " " + "-".repeat(widths[c])).append(" |");
        }
        text.append('\n');
        for (List<String> row : rows) {
            line(text, row, widths);
        }
        return text.toString();
    }

    private void line(StringBuilder text, List<String> cells, int[] widths) {
        text.append('|');
        for (int c = 0; c < widths.length; c++) {
            String cell = cells.get(c);
            String padding = " ".repeat(widths[c] - cell.length());
            text.append(' ').append(right[c] ? padding + cell : cell + padding).append(" |");
        }
        text.append('\n');
    }

    /** A cell's text: a | would end the cell, a line break the row. */
    private static String cell(String text) {
        return text.replace("\\", "\\\\").replace("|", "\\|").replace("\r", " ").replace("\n", " ");
    }
}
