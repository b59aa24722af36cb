package org.starl.lang.gen;

/**
 * How Java spells literals and escapes text in comments: the emitter's, and measured by the
 * lowering only where a limit of javac's counts the characters of a literal as written.
 */
final class JavaLiterals {
    private JavaLiterals() {
    }

    /** The Java text of a literal. */
    static String spelling(JavaModel.Literal literal) {
        if (literal instanceof JavaModel.LongLit lit) {
            return lit.value() + "L";
        }
        if (literal instanceof JavaModel.IntLit lit) {
            return Integer.toString(lit.value());
        }
        if (literal instanceof JavaModel.DoubleLit lit) {
            return lit.starlText();
        }
        if (literal instanceof JavaModel.WholeDoubleLit lit) {
            return lit.value() + ".0";
        }
        if (literal instanceof JavaModel.StringLit lit) {
            return string(lit.value());
        }
        if (literal instanceof JavaModel.BoolLit lit) {
            return Boolean.toString(lit.value());
        }
        return "null";
    }

    /** A Java string literal for {@code value}: printable ASCII as it is, the rest escaped. */
    static String string(String value) {
        StringBuilder text = new StringBuilder("\"");
        for (char c : value.toCharArray()) {
            switch (c) {
                case '"' -> text.append("\\\"");
                case '\\' -> text.append("\\\\");
                case '\n' -> text.append("\\n");
                case '\r' -> text.append("\\r");
                case '\t' -> text.append("\\t");
                default -> {
                    if (c < ' ' || c > '~') {
                        text.append(String.format("\\u%04x", (int) c));
                    } else {
                        text.append(c);
                    }
                }
            }
        }
        return text.append('"').toString();
    }

    /**
     * {@code text} safe in a comment: no {@code *}{@code /} to end a Javadoc comment early,
     * and no backslash-u that javac would read as a Unicode escape before it sees the comment.
     */
    static String comment(String text) {
        return text.replace("*/", "*&#47;").replace("\\u", "\\\\u");
    }
}
