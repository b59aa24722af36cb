package org.starl.sweep.report;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * A plain-text table for a terminal: the column names, a rule, the rows, each column padded to
 * its widest cell; a column of numbers is aligned right.
 */
final class TextTable {
    private final List<String> header;
    private final List<List<String>> rows = new ArrayList<>();
    private final boolean[] numbers;

    TextTable(List<String> header) {
        this.header = header.stream().map(TextTable::cell).toList();
        this.numbers = new boolean[header.size()];
        Arrays.fill(numbers, true);
    }

    /** Adds a row: the cells' texts, and which of them are numbers (a column of numbers only is aligned right). */
    void add(List<String> cells, boolean[] isNumber) {
        rows.add(cells.stream().map(TextTable::cell).toList());
        for (int c = 0; c < numbers.length; c++) {
            numbers[c] &= isNumber[c];
        }
    }

    int rowCount() {
        return rows.size();
    }

    /** The table, each line ending in a newline and without trailing blanks. */
    String render() {
        int[] widths = new int[header.size()];
        for (int c = 0; c < widths.length; c++) {
            widths[c] = header.get(c).length();
            for (List<String> row : rows) {
                widths[c] = Math.max(widths[c], row.get(c).length());
            }
        }
        StringBuilder text = new StringBuilder();
        line(text, header, widths, new boolean[widths.length]);
        List<String> rule = new ArrayList<>();
        for (int width : widths) {
            rule.add("-".repeat(width));
        }
        line(text, rule, widths, new boolean[widths.length]);
        for (List<String> row : rows) {
            line(text, row, widths, numbers);
        }
        return text.toString();
    }

    private static void line(StringBuilder text, List<String> cells, int[] widths, boolean[] right) {
        StringBuilder line = new StringBuilder();
        for (int c = 0; c < widths.length; c++) {
            if (c > 0) {
                line.append("  ");
            }
            String cell = cells.get(c);
            String padding = " ".repeat(widths[c] - cell.length());
            line.append(right[c] ? padding + cell : cell + padding);
        }
        text.append(line.toString().stripTrailing()).append('\n');
    }

    /** A cell on one line: line breaks and tabs written as escapes. */
    private static String cell(String text) {
        return text.replace("\\", "\\\\").replace("\n", "\\n").replace("\r", "\\r").replace("\t", "\\t");
    }
}
