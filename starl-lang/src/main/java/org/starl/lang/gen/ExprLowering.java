package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;
import org.starl.lang.ast.Expr;
import org.starl.lang.check.Analysis;
import org.starl.lang.check.Builtin;
import org.starl.lang.check.FunctionSymbol;
import org.starl.lang.check.Symbol;
import org.starl.lang.check.Type;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.gen.JavaModel.Call;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.Primitive;

/**
 * Lowers StarL expressions: literals, names (flags, enum constants, variables, shared
 * values), calls of functions and built-ins, indexing, fields and operators; and the
 * conversions a value needs where it is stored (a list copied, an Int widened, a boxed
 * value unboxed). Indexing, Int division and remainder go through the runtime's
 * {@code Builtins}, so that their errors are StarL run-time errors.
 */
final class ExprLowering {
    private final Analysis analysis;
    private final ProgramNames names;
    private final TypeMapping mapping;
    private final TextLowering texts;
    /** The lowered expressions whose Java value is boxed (a list's element, a shared value). */
    private final Set<JavaModel.Expr> boxed = Collections.newSetFromMap(new IdentityHashMap<>());
    private boolean usesBuiltins;
    /** Set when the program calls a coordination built-in: its class then asks for the coordination services. */
    private boolean usesCoordination;

    ExprLowering(Analysis analysis, ProgramNames names, TypeMapping mapping, TextLowering texts) {
        this.analysis = analysis;
        this.names = names;
        this.mapping = mapping;
        this.texts = texts;
    }

    /** True once an expression calls one of the runtime's statically imported {@code Builtins}. */
    boolean usesBuiltins() {
        return usesBuiltins;
    }

    /** True once the program calls a coordination built-in. */
    boolean usesCoordination() {
        return usesCoordination;
    }

    JavaModel.Expr expr(Expr expr) {
        if (expr instanceof Expr.IntLit lit) {
            return new JavaModel.LongLit(lit.value());
        }
        if (expr instanceof Expr.FloatLit lit) {
            return new JavaModel.DoubleLit(lit.text());
        }
        if (expr instanceof Expr.StringLit lit) {
            return texts.stringLiteral(lit.value());
        }
        if (expr instanceof Expr.BoolLit lit) {
            return new JavaModel.BoolLit(lit.value());
        }
        if (expr instanceof Expr.Name name) {
            return name(name);
        }
        if (expr instanceof Expr.Call call) {
            return call(call);
        }
        if (expr instanceof Expr.MethodCall call) {
            // An Int is a Java long everywhere: an int size would be an int in '- xs.size()' and
            // 'xs.size() + 1', which javac will not box where a Long is needed (a list's element).
            return new JavaModel.Cast(Primitive.LONG, new Call(expr(call.target()), "size", List.of()));
        }
        if (expr instanceof Expr.Index index) {
            return index(index);
        }
        if (expr instanceof Expr.Field field) {
            return new Call(expr(field.target()), field.field(), List.of());
        }
        if (expr instanceof Expr.Unary unary) {
            return new JavaModel.Unary(unary.op() == Expr.UnaryOp.NEGATE ? JavaModel.UnaryOp.NEGATE : JavaModel.UnaryOp.NOT,
                    expr(unary.operand()));
        }
        Expr.Binary binary = (Expr.Binary) expr;
        Type left = analysis.type(binary.left());
        Type right = analysis.type(binary.right());
        return binary(binary.op(), operand(binary.left(), right), left, operand(binary.right(), left), right);
    }

    /** An operand; an Int literal beside a Float is written as the Float it widens to ({@code 2.0}, not {@code 2L}). */
    JavaModel.Expr operand(Expr expr, Type other) {
        if (expr instanceof Expr.IntLit lit && other == Basic.FLOAT && Math.abs(lit.value()) < (1L << 53)) {
            return new JavaModel.WholeDoubleLit(lit.value());
        }
        return expr(expr);
    }

    private JavaModel.Expr name(Expr.Name name) {
        Symbol symbol = analysis.symbol(name);
        return switch (symbol.kind()) {
            case FLAG -> new Call(new Name("ctx"), symbol.name(), List.of());
            case ENUM_CONSTANT -> mapping.enumConstant((Type.EnumType) symbol.type(), symbol.name());
            case SHARED_SW -> new Call(field(symbol), "snapshot", List.of());
            default -> variable(symbol);
        };
    }

    /** A variable's current value ({@code get()} for a sharedmw). */
    JavaModel.Expr variable(Symbol symbol) {
        if (symbol.kind() == Symbol.Kind.SHARED_MW) {
            return boxedResult(new Call(field(symbol), "get", List.of()));
        }
        String local = names.locals().nameOf(symbol);
        return local != null ? new Name(local) : field(symbol);
    }

    /**
     * A field by name, qualified with the program class's {@code this} where a local of the
     * same name hides it (which also reaches past an effect class's fields).
     */
    JavaModel.Expr field(Symbol symbol) {
        String name = names.field(symbol);
        return names.qualifyFields() || names.locals().isLive(name)
                ? new JavaModel.Select(new JavaModel.This(names.className()), name)
                : new Name(name);
    }

    /** {@code expr}, noted as a boxed value. */
    JavaModel.Expr boxedResult(JavaModel.Expr expr) {
        boxed.add(expr);
        return expr;
    }

    private JavaModel.Expr index(Expr.Index index) {
        JavaModel.Expr position = expr(index.index());
        if (index.target() instanceof Expr.Name name && analysis.symbol(name).kind() == Symbol.Kind.SHARED_SW) {
            return boxedResult(new Call(field(analysis.symbol(name)), "get", List.of(position)));
        }
        return boxedResult(builtin("at", expr(index.target()), position,
                new JavaModel.StringLit(describe(index.target()))));
    }

    JavaModel.Expr binary(Expr.BinaryOp op, JavaModel.Expr left, Type leftType, JavaModel.Expr right,
                          Type rightType) {
        boolean ints = leftType == Basic.INT && rightType == Basic.INT;
        switch (op) {
            case ADD -> {
                if (leftType == Basic.STRING || rightType == Basic.STRING) {
                    return texts.concatenation(text(left, leftType), text(right, rightType));
                }
            }
            case DIVIDE -> {
                if (ints) {
                    return builtin("div", left, right);
                }
            }
            case REMAINDER -> {
                if (ints) {
                    return builtin("mod", left, right);
                }
            }
            case EQUAL, NOT_EQUAL -> {
                if (Type.isNumeric(leftType) || leftType == Basic.BOOL || leftType instanceof Type.EnumType) {
                    return new JavaModel.Binary(operator(op), unboxed(left, leftType), unboxed(right, rightType));
                }
                JavaModel.Expr equals = new Call(left, "equals", List.of(right));
                return op == Expr.BinaryOp.EQUAL ? equals : new JavaModel.Unary(JavaModel.UnaryOp.NOT, equals);
            }
            default -> {
            }
        }
        return new JavaModel.Binary(operator(op), left, right);
    }

    /** The Java operator of a StarL one: StarL's {@code and}, {@code or} are Java's conditional ones. */
    static JavaModel.BinaryOp operator(Expr.BinaryOp op) {
        return switch (op) {
            case OR -> JavaModel.BinaryOp.OR;
            case AND -> JavaModel.BinaryOp.AND;
            case EQUAL -> JavaModel.BinaryOp.EQUAL;
            case NOT_EQUAL -> JavaModel.BinaryOp.NOT_EQUAL;
            case LESS -> JavaModel.BinaryOp.LESS;
            case LESS_EQUAL -> JavaModel.BinaryOp.LESS_EQUAL;
            case GREATER -> JavaModel.BinaryOp.GREATER;
            case GREATER_EQUAL -> JavaModel.BinaryOp.GREATER_EQUAL;
            case ADD -> JavaModel.BinaryOp.ADD;
            case SUBTRACT -> JavaModel.BinaryOp.SUBTRACT;
            case MULTIPLY -> JavaModel.BinaryOp.MULTIPLY;
            case DIVIDE -> JavaModel.BinaryOp.DIVIDE;
            case REMAINDER -> JavaModel.BinaryOp.REMAINDER;
        };
    }

    /** An operand of string concatenation: Floats, positions and lists as StarL writes them. */
    JavaModel.Expr text(JavaModel.Expr value, Type type) {
        if (type == Basic.STRING || type == Basic.INT || type == Basic.BOOL) {
            return value;
        }
        return builtin("str", value);
    }

    /** A call of one of the runtime's {@code Builtins}. */
    JavaModel.Expr builtin(String name, JavaModel.Expr... args) {
        usesBuiltins = true;
        return new Call(null, name, List.of(args));
    }

    private JavaModel.Expr call(Expr.Call call) {
        Object callee = analysis.callee(call);
        if (callee instanceof FunctionSymbol target) {
            List<JavaModel.Expr> args = new ArrayList<>();
            for (int i = 0; i < call.args().size(); i++) {
                args.add(storedValue(call.args().get(i), target.params().get(i).type()));
            }
            return new Call(null, names.function(target), args);
        }
        Builtin builtin = (Builtin) callee;
        List<JavaModel.Expr> args = call.args().stream().map(this::expr).toList();
        Name ctx = new Name("ctx");
        return switch (builtin) {
            case GET_ID, NUM_BOTS, GET_TIME, GET_POS, GET_INPUT, GET_OBSTACLES, PLATFORM, RANDOM ->
                    new Call(ctx, builtin.starlName(), List.of());
            case LEADER -> {
                usesCoordination = true;
                yield new Call(ctx, "leader", List.of());
            }
            case BARRIER, PROPOSE, DECIDED, DECISION -> {
                usesCoordination = true;
                yield new Call(ctx, builtin.starlName(), args);
            }
            case DO_REACH_AVOID -> {
                boolean none = call.args().get(1) instanceof Expr.IntLit;
                yield new Call(ctx, "doReachAvoid", none ? List.of(args.get(0)) : args);
            }
            case UNION -> builtin("union", unsafeSet(call, 0, args), unsafeSet(call, 1, args));
            case WITHIN -> new Call(ctx, "within", List.of(args.get(0), unsafeSet(call, 1, args), args.get(2)));
            case LOG -> {
                Type type = analysis.type(call.args().get(0));
                yield new Call(ctx, "log", List.of(type == Basic.STRING ? args.get(0) : builtin("str", args.get(0))));
            }
            default -> builtin(builtin.starlName(), args.toArray(JavaModel.Expr[]::new));
        };
    }

    /** Argument {@code i}, an unsafe set: the literal 0 is the empty set. */
    private JavaModel.Expr unsafeSet(Expr.Call call, int i, List<JavaModel.Expr> args) {
        if (call.args().get(i) instanceof Expr.IntLit) {
            mapping.require("org.starl.runtime.geom.Obstacles");
            return new Name("Obstacles.NONE");
        }
        return args.get(i);
    }

    /** A value stored in a Java variable of StarL type {@code target}: lists copied unless fresh. */
    JavaModel.Expr storedValue(Expr expr, Type target) {
        JavaModel.Expr value = expr(expr);
        if (target instanceof Type.ListOf && !fresh(expr)) {
            return new JavaModel.New(JavaModel.Named.diamond("ArrayList"), List.of(value));
        }
        return converted(value, analysis.type(expr), target, false);
    }

    /** A value passed where Java expects the boxed type (a list element, a shared value). */
    JavaModel.Expr boxedValue(Expr expr, Type target) {
        return converted(expr(expr), analysis.type(expr), target, true);
    }

    /** {@code value} of type {@code from} as {@code target} needs it: an Int widened to a Float; {@code generic} if boxed. */
    JavaModel.Expr converted(JavaModel.Expr value, Type from, Type target, boolean generic) {
        if (target == Basic.FLOAT && from == Basic.INT) {
            if (value instanceof JavaModel.LongLit lit && lit.value() > -1_000_000_000_000_000L
                    && lit.value() < 1_000_000_000_000_000L) {
                // A literal of at most 15 digits, exact as a double: written as one.
                return new JavaModel.WholeDoubleLit(lit.value());
            }
            return generic || boxed.contains(value) ? new JavaModel.Cast(Primitive.DOUBLE, value) : value;
        }
        return value;
    }

    /** {@code value} as the primitive of {@code type} if it is boxed. */
    JavaModel.Expr unboxed(JavaModel.Expr value, Type type) {
        if (!boxed.contains(value)) {
            return value;
        }
        return new JavaModel.Cast(type == Basic.INT ? Primitive.LONG : type == Basic.FLOAT ? Primitive.DOUBLE
                : Primitive.BOOLEAN, value);
    }

    /** True if the list {@code expr} evaluates to is a new one that nothing else refers to. */
    private boolean fresh(Expr expr) {
        return expr instanceof Expr.Call call && analysis.callee(call) instanceof FunctionSymbol;
    }

    /** How a run-time error names the list {@code list}. */
    static String describe(Expr list) {
        if (list instanceof Expr.Name name) {
            return name.name();
        }
        if (list instanceof Expr.Call call) {
            return call.name() + "()";
        }
        if (list instanceof Expr.Index index && index.target() instanceof Expr.Name name) {
            return name.name() + "[...]";
        }
        return "the list";
    }
}
