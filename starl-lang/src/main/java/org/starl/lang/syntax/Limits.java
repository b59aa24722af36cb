package org.starl.lang.syntax;

/**
 * The limits of the language (docs/language.md, "Limits"): a program within them compiles, a
 * program beyond them is refused with a diagnostic at the place that goes beyond. Each value
 * is far above what a hand-written program needs and far enough below what the Java class
 * file and javac take that the generated code always fits.
 */
public final class Limits {
    /**
     * Bytes of one source file (1 MiB, some hundred times the largest app). The compiler holds
     * the text, its tokens and its parse tree in memory at once, a few hundred bytes a token:
     * 1 MiB of the densest text (half a million tokens) needs about 256 MB of heap. A file is
     * refused before it is read, by its size.
     */
    public static final int MAX_SOURCE_BYTES = 1024 * 1024;

    /**
     * Levels of expression nesting: how many constructs may enclose an operand. Each operator
     * (binary or unary), call, index, field or method access and pair of parentheses puts its
     * operands one level deeper; {@code a + b + c} is nested as {@code (a + b) + c}, as in Java,
     * so its {@code a} is two levels deep.
     */
    public static final int MAX_EXPRESSION_DEPTH = 1000;

    /**
     * Levels of statement nesting: how many statements may enclose a statement. The statements
     * of an {@code if}, {@code elseif}, {@code else}, loop or one-line {@code if} are one level
     * deeper than it; each {@code elseif} is one level deeper than the branch before it, since
     * Java nests it as {@code else if}.
     */
    public static final int MAX_STATEMENT_DEPTH = 200;

    /**
     * Characters of a name. Generated Java names add a few characters to it; a class file
     * takes names of up to 65535 bytes.
     */
    public static final int MAX_NAME_LENGTH = 255;

    /**
     * Characters of the value of one string literal (an escape is one character). A class
     * file holds a string constant of at most 65535 bytes, and one character takes up to 3.
     */
    public static final int MAX_STRING_LENGTH = 16_384;

    /**
     * Parameters of one function. A Java method takes at most 255 slots, an Int or a Float two
     * of them and the program object one; 64 leaves room for what generated methods add.
     */
    public static final int MAX_PARAMETERS = 64;

    private Limits() {
    }
}
