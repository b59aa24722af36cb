package org.starl.lang.check;

import java.util.List;
import org.starl.lang.ast.Expr;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.NearestName;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * Types the expressions of a program for the {@link Checker}: literals, names, indexing,
 * fields and operators here, calls through {@link CallTypes}; reports the type errors in
 * them and records each expression's type in the {@link Analysis}.
 */
final class ExprTypes {
    private static final List<String> POSITION_FIELDS = List.of("x", "y", "z");
    private final Analysis analysis;
    private final Reporter reporter;
    private final CallTypes calls;

    ExprTypes(Analysis analysis, Reporter reporter) {
        this.analysis = analysis;
        this.reporter = reporter;
        this.calls = new CallTypes(analysis, reporter, this);
    }

    /** The calls' part of the typing. */
    CallTypes calls() {
        return calls;
    }

    /** Types {@code expr} and what is in it, reporting its errors; records and returns its type. */
    Type typeOf(Expr expr) {
        Type type = compute(expr);
        analysis.types.put(expr, type);
        return type;
    }

    private Type compute(Expr expr) {
        if (expr instanceof Expr.IntLit) {
            return Basic.INT;
        }
        if (expr instanceof Expr.FloatLit) {
            return Basic.FLOAT;
        }
        if (expr instanceof Expr.StringLit) {
            return Basic.STRING;
        }
        if (expr instanceof Expr.BoolLit) {
            return Basic.BOOL;
        }
        if (expr instanceof Expr.Name name) {
            return nameType(name);
        }
        if (expr instanceof Expr.Call call) {
            return calls.callType(call);
        }
        if (expr instanceof Expr.MethodCall call) {
            return calls.methodType(call, value(call.target()));
        }
        if (expr instanceof Expr.Index index) {
            return indexType(index);
        }
        if (expr instanceof Expr.Field field) {
            return fieldType(field);
        }
        if (expr instanceof Expr.Unary unary) {
            return unaryType(unary);
        }
        Expr.Binary binary = (Expr.Binary) expr;
        return binaryType(binary.op(), binary.span(), value(binary.left()), value(binary.right()), binary.op().symbol());
    }

    /** The type of an operand, which must be a value. */
    Type value(Expr expr) {
        Type type = typeOf(expr);
        if (type == Basic.VOID) {
            reportNoValue(expr);
            return Basic.ERROR;
        }
        return type;
    }

    private Type nameType(Expr.Name name) {
        Symbol symbol = analysis.symbol(name);
        if (symbol == null || symbol.type() == null) {
            return Basic.ERROR;
        }
        if (symbol.kind() == Symbol.Kind.SHARED_SW && symbol.type() != Basic.ERROR) {
            return new Type.ListOf(symbol.type());
        }
        return symbol.type();
    }

    private Type indexType(Expr.Index index) {
        Type target = value(index.target());
        Type position = value(index.index());
        if (position != Basic.INT && position != Basic.ERROR) {
            reporter.report(DiagnosticCode.INDEX_NOT_INT, index.index().span(), position);
        }
        if (target instanceof Type.ListOf list) {
            return list.element();
        }
        if (target != Basic.ERROR) {
            reporter.report(DiagnosticCode.NOT_INDEXABLE, index.span(), target);
        }
        return Basic.ERROR;
    }

    private Type fieldType(Expr.Field field) {
        Type target = value(field.target());
        if (target == Basic.POSITION && POSITION_FIELDS.contains(field.field())) {
            return Basic.FLOAT;
        }
        if (target != Basic.ERROR) {
            reporter.reportSuggesting(DiagnosticCode.NO_SUCH_FIELD, field.span(),
                    () -> target == Basic.POSITION ? NearestName.among(field.field(), POSITION_FIELDS) : null,
                    target, field.field());
        }
        return Basic.ERROR;
    }

    private Type unaryType(Expr.Unary unary) {
        Type operand = value(unary.operand());
        if (operand == Basic.ERROR) {
            return Basic.ERROR;
        }
        if (unary.op() == Expr.UnaryOp.NEGATE && Type.isNumeric(operand)) {
            return operand;
        }
        if (unary.op() == Expr.UnaryOp.NOT && operand == Basic.BOOL) {
            return Basic.BOOL;
        }
        reporter.report(DiagnosticCode.UNARY_OPERATOR_TYPE, unary.span(), unary.op().symbol(), operand);
        return Basic.ERROR;
    }

    /** The type of {@code left op right} (written {@code symbol}), or the error type after reporting why it has none. */
    Type binaryType(Expr.BinaryOp op, Span span, Type left, Type right, String symbol) {
        if (left == Basic.ERROR || right == Basic.ERROR) {
            return Basic.ERROR;
        }
        Type result = switch (op) {
            case OR, AND -> left == Basic.BOOL && right == Basic.BOOL ? Basic.BOOL : null;
            case EQUAL, NOT_EQUAL -> (Type.isNumeric(left) && Type.isNumeric(right)) || left.equals(right)
                    ? Basic.BOOL : null;
            case LESS, LESS_EQUAL, GREATER, GREATER_EQUAL -> Type.isNumeric(left) && Type.isNumeric(right)
                    ? Basic.BOOL : null;
            case ADD -> left == Basic.STRING || right == Basic.STRING ? Basic.STRING : arithmetic(left, right);
            case SUBTRACT, MULTIPLY, DIVIDE, REMAINDER -> arithmetic(left, right);
        };
        if (result == null) {
            reporter.report(DiagnosticCode.OPERATOR_TYPES, span, symbol, left, right);
            return Basic.ERROR;
        }
        return result;
    }

    private static Type arithmetic(Type left, Type right) {
        if (!Type.isNumeric(left) || !Type.isNumeric(right)) {
            return null;
        }
        return left == Basic.INT && right == Basic.INT ? Basic.INT : Basic.FLOAT;
    }

    /** Reports that {@code expr}, a call of something that returns nothing, has no value. */
    void reportNoValue(Expr expr) {
        String name = expr instanceof Expr.Call call ? call.name()
                : expr instanceof Expr.MethodCall call ? call.method() : "this";
        reporter.report(DiagnosticCode.NO_VALUE, expr.span(), name);
    }
}
