package org.starl.lang.ast;

import java.util.ArrayList;
import java.util.List;
import org.starl.lang.diag.Span;

/** A statement of a function or an effect. */
public sealed interface Stmt permits Item.VarDecl, Item.SharedDecl, Stmt.Assign, Stmt.Step, Stmt.If, Stmt.For,
        Stmt.Foreach, Stmt.While, Stmt.Return, Stmt.ExprStmt {

    /** Where the statement's leading token is. */
    Span span();

    /** The statement lists nested directly in this one: an if's branches and a loop's body. */
    default List<List<Stmt>> bodies() {
        if (this instanceof If branches) {
            List<List<Stmt>> bodies = new ArrayList<>();
            branches.branches().forEach(branch -> bodies.add(branch.body()));
            if (branches.otherwise() != null) {
                bodies.add(branches.otherwise());
            }
            return bodies;
        }
        if (this instanceof For loop) {
            return List.of(loop.body());
        }
        if (this instanceof Foreach loop) {
            return List.of(loop.body());
        }
        if (this instanceof While loop) {
            return List.of(loop.body());
        }
        return List.of();
    }

    /** The assignment operators. */
    enum AssignOp {
        ASSIGN("="), ADD("+="), SUBTRACT("-="), MULTIPLY("*="), DIVIDE("/=");

        private final String symbol;

        AssignOp(String symbol) {
            this.symbol = symbol;
        }

        /** As written. */
        public String symbol() {
            return symbol;
        }

        /** For a compound assignment, the operator it applies; null for {@code =}. */
        public Expr.BinaryOp binary() {
            return switch (this) {
                case ASSIGN -> null;
                case ADD -> Expr.BinaryOp.ADD;
                case SUBTRACT -> Expr.BinaryOp.SUBTRACT;
                case MULTIPLY -> Expr.BinaryOp.MULTIPLY;
                case DIVIDE -> Expr.BinaryOp.DIVIDE;
            };
        }
    }

    /** {@code target op value}; {@code span} is the operator's. */
    record Assign(Span span, Expr target, AssignOp op, Expr value) implements Stmt {
    }

    /** {@code target++} or {@code target--}; {@code span} is the operator's. */
    record Step(Span span, Expr target, boolean increment) implements Stmt {
    }

    /** One {@code if}/{@code elseif} condition with its statements. */
    record Branch(Expr condition, List<Stmt> body) {
        /** Copies the list. */
        public Branch {
            body = List.copyOf(body);
        }
    }

    /** {@code if} with its {@code elseif}s; {@code otherwise} is null without {@code else}. */
    record If(Span span, List<Branch> branches, List<Stmt> otherwise) implements Stmt {
        /** Copies the lists. */
        public If {
            branches = List.copyOf(branches);
            otherwise = otherwise == null ? null : List.copyOf(otherwise);
        }
    }

    /** {@code for var = from to to ... end}, inclusive, step 1. */
    record For(Span span, String var, Span varSpan, Expr from, Expr to, List<Stmt> body) implements Stmt {
        /** Copies the list. */
        public For {
            body = List.copyOf(body);
        }
    }

    /** {@code foreach var in list ... end}. */
    record Foreach(Span span, String var, Span varSpan, Expr list, List<Stmt> body) implements Stmt {
        /** Copies the list. */
        public Foreach {
            body = List.copyOf(body);
        }
    }

    /** {@code while condition ... end}. */
    record While(Span span, Expr condition, List<Stmt> body) implements Stmt {
        /** Copies the list. */
        public While {
            body = List.copyOf(body);
        }
    }

    /** {@code return [value]}; {@code value} may be null. */
    record Return(Span span, Expr value) implements Stmt {
    }

    /** An expression used as a statement (a call). */
    record ExprStmt(Span span, Expr expr) implements Stmt {
    }
}
