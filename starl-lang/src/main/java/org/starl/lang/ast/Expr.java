package org.starl.lang.ast;

import java.util.List;
import org.starl.lang.diag.Span;

/**
 * An expression. Nodes are compared by identity in the analysis (two {@code x} in one line
 * are different uses), so the analysis keys its tables with {@link java.util.IdentityHashMap}.
 */
public sealed interface Expr {

    /** Where the node's own token is: the literal, the name, the operator, the '[' or the '.'. */
    Span span();

    /** An integer literal. */
    record IntLit(Span span, long value) implements Expr {
    }

    /** A floating-point literal, with its text as written. */
    record FloatLit(Span span, double value, String text) implements Expr {
    }

    /** A string literal, escapes already decoded. */
    record StringLit(Span span, String value) implements Expr {
    }

    /** {@code true} or {@code false}. */
    record BoolLit(Span span, boolean value) implements Expr {
    }

    /** A name used as a value. */
    record Name(Span span, String name) implements Expr {
    }

    /** A call of a function or built-in by name. */
    record Call(Span span, String name, List<Expr> args) implements Expr {
        /** Copies the list. */
        public Call {
            args = List.copyOf(args);
        }
    }

    /** {@code target.method(args)}; {@code span} is the method name's. */
    record MethodCall(Span span, Expr target, String method, List<Expr> args) implements Expr {
        /** Copies the list. */
        public MethodCall {
            args = List.copyOf(args);
        }
    }

    /** {@code target[index]}; {@code span} is the '['. */
    record Index(Span span, Expr target, Expr index) implements Expr {
    }

    /** {@code target.field}; {@code span} is the field name's. */
    record Field(Span span, Expr target, String field) implements Expr {
    }

    /** The unary operators. */
    enum UnaryOp {
        NEGATE("-"), NOT("!");

        private final String symbol;

        UnaryOp(String symbol) {
            this.symbol = symbol;
        }

        /** As Java and StarL write it. */
        public String symbol() {
            return symbol;
        }
    }

    /** {@code op operand}. */
    record Unary(Span span, UnaryOp op, Expr operand) implements Expr {
    }

    /** The binary operators. */
    enum BinaryOp {
        OR("||"), AND("&&"), EQUAL("=="), NOT_EQUAL("!="), LESS("<"), LESS_EQUAL("<="), GREATER(">"),
        GREATER_EQUAL(">="), ADD("+"), SUBTRACT("-"), MULTIPLY("*"), DIVIDE("/"), REMAINDER("%");

        private final String symbol;

        BinaryOp(String symbol) {
            this.symbol = symbol;
        }

        /** As Java writes it (StarL's {@code and}/{@code or} are the same operators). */
        public String symbol() {
            return symbol;
        }

        /** True for {@code + - * / %}. */
        public boolean isArithmetic() {
            return ordinal() >= ADD.ordinal();
        }

        /** True for {@code < <= > >=}. */
        public boolean isOrdering() {
            return this == LESS || this == LESS_EQUAL || this == GREATER || this == GREATER_EQUAL;
        }
    }

    /** {@code left op right}; {@code span} is the operator's. */
    record Binary(Span span, BinaryOp op, Expr left, Expr right) implements Expr {
    }
}
