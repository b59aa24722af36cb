package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.starl.lang.gen.JavaModel.Call;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.StringLit;

/**
 * Text within the class-file format's limits: a string literal too long for the constant
 * pool is a text constant of the class, and a concatenation never folds more constant
 * characters together than one constant may hold.
 */
final class TextLowering {
    /** A string literal longer than this is a text constant built when the class is initialised. */
    static final int INLINE_LITERAL_CHARS = 1_000;
    /**
     * The most characters of constants one string concatenation may fold together: javac
     * joins them into one constant, whose modified UTF-8 (up to three bytes a character) may
     * not exceed 65,535 bytes.
     */
    static final int CONCATENATED_CONSTANT_CHARS = 10_000;
    /** The length of each literal piece of a text constant. */
    static final int TEXT_PIECE_CHARS = 8_000;

    /** Characters of constants in a string concatenation, by its lowered expression. */
    private final Map<JavaModel.Expr, Integer> constantChars = new IdentityHashMap<>();
    /** Long string literals: their text constants (static fields) by value, in order. */
    private final Map<String, String> texts = new LinkedHashMap<>();
    private final List<JavaModel.Field> textFields = new ArrayList<>();

    /** The static fields of the text constants made so far, in order. */
    List<JavaModel.Field> textFields() {
        return textFields;
    }

    /**
     * {@code left + right} for strings. javac folds the constants of one concatenation into
     * one constant (a folded literal, or the recipe of an invokedynamic), which may not
     * exceed the constant pool's 65,535 bytes: past {@link #CONCATENATED_CONSTANT_CHARS}
     * characters, each operand that holds constants becomes a concatenation of its own.
     */
    JavaModel.Expr concatenation(JavaModel.Expr left, JavaModel.Expr right) {
        int leftChars = constantChars(left);
        int rightChars = constantChars(right);
        if (leftChars + rightChars > CONCATENATED_CONSTANT_CHARS) {
            left = leftChars == 0 ? left : separate(left);
            right = rightChars == 0 ? right : separate(right);
            leftChars = 0;
            rightChars = 0;
        }
        JavaModel.Expr result = new JavaModel.Binary(JavaModel.BinaryOp.ADD, left, right);
        constantChars.put(result, leftChars + rightChars);
        return result;
    }

    /** Characters of constants {@code expr} adds to a concatenation it is part of. */
    private int constantChars(JavaModel.Expr expr) {
        Integer known = constantChars.get(expr);
        if (known != null) {
            return known;
        }
        if (expr instanceof JavaModel.BoolLit) {
            return 5;
        }
        if (expr instanceof JavaModel.Literal literal && !(literal instanceof JavaModel.NullLit)) {
            // As javac counts them: the characters of the literal as the emitter writes it.
            return JavaLiterals.spelling(literal).length();
        }
        return 0;
    }

    /** {@code expr} as a value javac does not fold into the concatenation around it. */
    private JavaModel.Expr separate(JavaModel.Expr expr) {
        if (expr instanceof StringLit literal) {
            return new Name(textConstant(literal.value()));
        }
        return new Call(new Name("String"), "valueOf", List.of(expr));
    }

    /** A string literal: as it is if short, else a text constant of the class. */
    JavaModel.Expr stringLiteral(String value) {
        return value.length() <= INLINE_LITERAL_CHARS ? new StringLit(value) : new Name(textConstant(value));
    }

    /**
     * The name of a static field holding {@code value}, built when the class is initialised:
     * not a constant, so javac neither folds it into a longer one nor keeps it whole in the
     * constant pool.
     */
    private String textConstant(String value) {
        String known = texts.get(value);
        if (known != null) {
            return known;
        }
        String name = "text" + (texts.size() + 1);
        texts.put(value, name);
        textFields.add(new JavaModel.Field(null, JavaModel.Modifiers.PRIVATE_STATIC_FINAL, new JavaModel.Named("String"),
                name, text(value)));
        return name;
    }

    /**
     * An expression of any text that is not a compile-time constant: {@code String.join}
     * over literal pieces short enough for the constant pool, evaluated where it stands.
     */
    static JavaModel.Expr text(String value) {
        List<JavaModel.Expr> pieces = new ArrayList<>();
        pieces.add(new StringLit(""));
        for (int from = 0; from < value.length(); from += TEXT_PIECE_CHARS) {
            pieces.add(new StringLit(value.substring(from, Math.min(value.length(), from + TEXT_PIECE_CHARS))));
        }
        return new Call(new Name("String"), "join", pieces, true);
    }
}
