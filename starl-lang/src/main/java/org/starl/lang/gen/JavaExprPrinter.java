package org.starl.lang.gen;

import java.util.List;

/**
 * How the emitter spells expressions and types: Java's operators, with the parentheses its
 * precedence needs and no others, calls, literals ({@link JavaLiterals}) and type names.
 */
final class JavaExprPrinter {
    static final int ASSIGNMENT = 1;
    private static final int OR = 3;
    private static final int AND = 4;
    private static final int EQUALITY = 8;
    private static final int RELATIONAL = 9;
    private static final int ADDITIVE = 11;
    private static final int MULTIPLICATIVE = 12;
    private static final int UNARY = 13;
    private static final int POSTFIX = 14;
    private static final int PRIMARY = 15;

    private final Indents indents;
    /** The indentation level of the line being printed: arguments on lines of their own are two deeper. */
    private int depth;

    /** The indentation of a level. */
    interface Indents {
        String of(int level);
    }

    JavaExprPrinter(Indents indents) {
        this.indents = indents;
    }

    /** The text of {@code expr} on a line at indentation {@code depth}, in parentheses if its precedence is below {@code context}. */
    String print(JavaModel.Expr expr, int depth, int context) {
        this.depth = depth;
        return expr(expr, context);
    }

    /** The text of a type. */
    static String type(JavaModel.TypeRef type) {
        if (type instanceof JavaModel.Primitive primitive) {
            return switch (primitive) {
                case LONG -> "long";
                case DOUBLE -> "double";
                case BOOLEAN -> "boolean";
                case INT -> "int";
                case VOID -> "void";
            };
        }
        JavaModel.Named named = (JavaModel.Named) type;
        if (named.diamond()) {
            return named.name() + "<>";
        }
        if (named.args().isEmpty()) {
            return named.name();
        }
        StringBuilder text = new StringBuilder(named.name()).append('<');
        for (int i = 0; i < named.args().size(); i++) {
            text.append(i == 0 ? "" : ", ").append(type(named.args().get(i)));
        }
        return text.append('>').toString();
    }

    static String operator(JavaModel.BinaryOp op) {
        return switch (op) {
            case OR -> "||";
            case AND -> "&&";
            case EQUAL -> "==";
            case NOT_EQUAL -> "!=";
            case LESS -> "<";
            case LESS_EQUAL -> "<=";
            case GREATER -> ">";
            case GREATER_EQUAL -> ">=";
            case ADD -> "+";
            case SUBTRACT -> "-";
            case MULTIPLY -> "*";
            case DIVIDE -> "/";
            case REMAINDER -> "%";
        };
    }

    private static String operator(JavaModel.UnaryOp op) {
        return op == JavaModel.UnaryOp.NEGATE ? "-" : "!";
    }

    private static int precedence(JavaModel.Expr expr) {
        if (expr instanceof JavaModel.Binary binary) {
            return switch (binary.op()) {
                case OR -> OR;
                case AND -> AND;
                case EQUAL, NOT_EQUAL -> EQUALITY;
                case LESS, LESS_EQUAL, GREATER, GREATER_EQUAL -> RELATIONAL;
                case ADD, SUBTRACT -> ADDITIVE;
                default -> MULTIPLICATIVE;
            };
        }
        if (expr instanceof JavaModel.Unary || expr instanceof JavaModel.Cast) {
            return UNARY;
        }
        if (expr instanceof JavaModel.Literal literal && JavaLiterals.spelling(literal).startsWith("-")) {
            return UNARY;
        }
        if (expr instanceof JavaModel.Postfix) {
            return POSTFIX;
        }
        if (expr instanceof JavaModel.Assign) {
            return ASSIGNMENT;
        }
        return PRIMARY;
    }

    /** The expression's text, in parentheses if its precedence is below {@code context}. */
    private String expr(JavaModel.Expr expr, int context) {
        String text = bare(expr);
        return precedence(expr) < context ? "(" + text + ")" : text;
    }

    private String bare(JavaModel.Expr expr) {
        if (expr instanceof JavaModel.Literal literal) {
            return JavaLiterals.spelling(literal);
        }
        if (expr instanceof JavaModel.Name name) {
            return name.name();
        }
        if (expr instanceof JavaModel.This self) {
            return self.outer() == null ? "this" : self.outer() + ".this";
        }
        if (expr instanceof JavaModel.Select select) {
            return expr(select.target(), PRIMARY) + "." + select.name();
        }
        if (expr instanceof JavaModel.TableValue value) {
            return value.type() + ".VALUES[" + value.index() + "]";
        }
        if (expr instanceof JavaModel.Call call) {
            String target = call.target() == null ? "" : expr(call.target(), PRIMARY) + ".";
            return target + call.name() + "(" + args(call.args(), call.argsOnLines()) + ")";
        }
        if (expr instanceof JavaModel.SuperCall call) {
            return "super(" + args(call.args(), false) + ")";
        }
        if (expr instanceof JavaModel.New created) {
            return "new " + type(created.type()) + "(" + args(created.args(), false) + ")";
        }
        if (expr instanceof JavaModel.Binary binary) {
            int own = precedence(binary);
            // Left-associative: an operand of the same precedence needs parentheses on the right only.
            return expr(binary.left(), own) + " " + operator(binary.op()) + " " + expr(binary.right(), own + 1);
        }
        if (expr instanceof JavaModel.Unary unary) {
            JavaModel.Expr operand = unary.operand();
            String op = operator(unary.op());
            // '- -x' and '--x' differ: an operand that starts with the same sign is parenthesised.
            boolean clash = operand instanceof JavaModel.Unary inner && inner.op() == unary.op()
                    || operand instanceof JavaModel.Literal literal && JavaLiterals.spelling(literal).startsWith(op);
            return op + (clash ? "(" + bare(operand) + ")" : expr(operand, UNARY));
        }
        if (expr instanceof JavaModel.Cast cast) {
            return "(" + type(cast.type()) + ") " + expr(cast.operand(), UNARY);
        }
        if (expr instanceof JavaModel.Assign assign) {
            String op = assign.compound() == null ? "=" : operator(assign.compound()) + "=";
            return expr(assign.target(), PRIMARY) + " " + op + " " + expr(assign.value(), ASSIGNMENT);
        }
        if (expr instanceof JavaModel.Postfix postfix) {
            return expr(postfix.operand(), POSTFIX) + (postfix.increment() ? "++" : "--");
        }
        JavaModel.MethodRef ref = (JavaModel.MethodRef) expr;
        return expr(ref.target(), PRIMARY) + "::" + ref.name();
    }

    private String args(List<JavaModel.Expr> args, boolean onLines) {
        StringBuilder text = new StringBuilder();
        String indent = indents.of(depth + 2);
        for (int i = 0; i < args.size(); i++) {
            if (onLines) {
                text.append('\n').append(indent);
            } else if (i > 0) {
                text.append(", ");
            }
            text.append(expr(args.get(i), ASSIGNMENT));
            if (onLines && i < args.size() - 1) {
                text.append(',');
            }
        }
        return text.toString();
    }
}
