package org.starl.lang.check;

import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.Stmt;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.NearestName;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * The check stage: types every expression and reports every type error it finds, in one
 * run: assignments, operators, conditions, call arguments, returns, writes to read-only
 * values, writes to another robot's {@code sharedsw} slot, and statements that can never run.
 * An expression with an error gets the type {@link Basic#ERROR}, which is accepted
 * everywhere, so that one mistake is reported once.
 */
public final class Checker {
    private static final List<String> POSITION_FIELDS = List.of("x", "y", "z");
    private static final List<String> LIST_METHODS = List.of("size", "add", "remove", "clear");
    private final Analysis analysis;
    private final Reporter reporter;
    /** Symbols assigned somewhere: a variable initialised with getId() is the robot's id only if it is not. */
    private final Set<Symbol> assigned = Collections.newSetFromMap(new IdentityHashMap<>());
    private FunctionSymbol function;

    private Checker(Analysis analysis, Reporter reporter) {
        this.analysis = analysis;
        this.reporter = reporter;
    }

    /**
     * Checks a program after the resolve stage, whether or not it reported name errors (a
     * name it could not resolve has the error type, so nothing that follows from it is
     * reported again); adds the types to {@code analysis}.
     */
    public static Analysis check(Analysis analysis, Reporter reporter) {
        new Checker(analysis, reporter).run();
        return analysis;
    }

    private void run() {
        List<Item> items = analysis.program.items();
        items.forEach(item -> collectAssigned(item));
        boolean anyBlock = false;
        for (Item item : items) {
            if (item instanceof Item.VarDecl decl) {
                initialiser(decl.init(), analysis.declared(decl), decl.name());
            } else if (item instanceof Item.SharedDecl decl) {
                initialiser(decl.init(), analysis.declared(decl), decl.name());
            } else if (item instanceof Item.FunDecl decl) {
                function(decl);
            } else if (item instanceof Item.BlockDecl decl) {
                anyBlock = true;
                condition(decl.guard(), "guard of block '" + decl.name() + "'");
                function = null;
                body(decl.effect());
            }
        }
        if (!anyBlock) {
            reporter.report(DiagnosticCode.NO_BLOCKS, items.isEmpty() ? Span.NONE : items.get(0).span());
        }
    }

    private void initialiser(Expr init, Symbol symbol, String name) {
        if (init != null && symbol != null) {
            expectAssignable(init, typeOf(init), symbol.type(), "'" + name + "'");
        }
    }

    private void function(Item.FunDecl decl) {
        function = analysis.function(decl);
        boolean completes = body(decl.body());
        if (completes && function.result() != Basic.VOID && function.result() != Basic.ERROR) {
            reporter.report(DiagnosticCode.MISSING_RETURN, decl.span(), decl.name(), function.result());
        }
        function = null;
    }

    // ---- statements ---------------------------------------------------------------------

    /** Checks a statement list; returns true if its end can be reached. */
    private boolean body(List<Stmt> stmts) {
        boolean reachable = true;
        boolean reported = false;
        for (Stmt stmt : stmts) {
            if (!reachable && !reported) {
                reporter.report(DiagnosticCode.UNREACHABLE, stmt.span());
                reported = true;
            }
            boolean completes = stmt(stmt);
            reachable = reachable && completes;
        }
        return reachable;
    }

    /** Checks one statement; returns true if it can complete normally (as Java defines it). */
    private boolean stmt(Stmt stmt) {
        if (stmt instanceof Item.VarDecl decl) {
            initialiser(decl.init(), analysis.declared(decl), decl.name());
        } else if (stmt instanceof Item.SharedDecl decl) {
            if (decl.init() != null) {
                typeOf(decl.init());
            }
        } else if (stmt instanceof Stmt.Assign assign) {
            assign(assign);
        } else if (stmt instanceof Stmt.Step step) {
            Type type = place(step.target());
            if (type != Basic.ERROR && !Type.isNumeric(type)) {
                reporter.report(DiagnosticCode.UNARY_OPERATOR_TYPE, step.span(), step.increment() ? "++" : "--", type);
            }
        } else if (stmt instanceof Stmt.If branches) {
            boolean completes = branches.otherwise() == null;
            for (Stmt.Branch branch : branches.branches()) {
                condition(branch.condition(), "condition of 'if'");
                completes |= body(branch.body());
            }
            if (branches.otherwise() != null) {
                completes |= body(branches.otherwise());
            }
            return completes;
        } else if (stmt instanceof Stmt.For loop) {
            bound(loop.from(), "lower");
            bound(loop.to(), "upper");
            body(loop.body());
        } else if (stmt instanceof Stmt.Foreach loop) {
            foreach(loop);
        } else if (stmt instanceof Stmt.While loop) {
            condition(loop.condition(), "condition of 'while'");
            Boolean constant = Constants.condition(loop.condition(), analysis);
            if (constant != null) {
                analysis.constantConditions.put(loop, constant);
            }
            body(loop.body());
            return !Boolean.TRUE.equals(constant);
        } else if (stmt instanceof Stmt.Return ret) {
            returnStmt(ret);
            return false;
        } else if (stmt instanceof Stmt.ExprStmt exprStmt) {
            Expr expr = exprStmt.expr();
            if (expr instanceof Expr.Call || expr instanceof Expr.MethodCall) {
                statementCall(expr);
            } else if (typeOf(expr) != Basic.ERROR || !(expr instanceof Expr.Name)) {
                // An unresolved name alone (a misspelt keyword, say) is reported as such, not again here.
                reporter.report(DiagnosticCode.NOT_A_STATEMENT, expr.span());
            }
        }
        return true;
    }

    private void assign(Stmt.Assign assign) {
        Type target = place(assign.target());
        Type value = typeOf(assign.value());
        Expr.BinaryOp op = assign.op().binary();
        if (op != null) {
            value = binaryType(op, assign.span(), target, value, assign.op().symbol());
        }
        expectAssignable(assign.value(), value, target, describeTarget(assign.target()));
    }

    private void foreach(Stmt.Foreach loop) {
        Type list = typeOf(loop.list());
        Type element = Basic.ERROR;
        if (list instanceof Type.ListOf of) {
            element = of.element();
        } else if (list != Basic.ERROR) {
            reporter.report(DiagnosticCode.FOREACH_NOT_LIST, loop.list().span(), list);
        }
        analysis.declared(loop).setType(element);
        body(loop.body());
    }

    private void returnStmt(Stmt.Return ret) {
        if (function == null) {
            reporter.report(DiagnosticCode.RETURN_OUTSIDE_FUNCTION, ret.span());
            if (ret.value() != null) {
                typeOf(ret.value());
            }
            return;
        }
        Type result = function.result();
        if (ret.value() == null) {
            if (result != Basic.VOID && result != Basic.ERROR) {
                reporter.report(DiagnosticCode.RETURN_MISSING_VALUE, ret.span(), function.name(), result);
            }
            return;
        }
        Type value = typeOf(ret.value());
        if (result == Basic.VOID) {
            reporter.report(DiagnosticCode.RETURN_UNEXPECTED_VALUE, ret.value().span(), function.name());
        } else if (value == Basic.VOID) {
            reportNoValue(ret.value());
        } else if (!Type.assignable(result, value)) {
            reporter.report(DiagnosticCode.RETURN_TYPE, ret.value().span(), function.name(), result, value);
        }
    }

    private void condition(Expr expr, String what) {
        Type type = typeOf(expr);
        if (type == Basic.VOID) {
            reportNoValue(expr);
        } else if (type != Basic.BOOL && type != Basic.ERROR) {
            reporter.report(DiagnosticCode.CONDITION_NOT_BOOL, expr.span(), what, type);
        }
    }

    private void bound(Expr expr, String which) {
        Type type = typeOf(expr);
        if (type == Basic.VOID) {
            reportNoValue(expr);
        } else if (type != Basic.INT && type != Basic.ERROR) {
            reporter.report(DiagnosticCode.LOOP_BOUND, expr.span(), which, type);
        }
    }

    private void expectAssignable(Expr expr, Type value, Type target, String targetText) {
        if (value == Basic.VOID) {
            reportNoValue(expr);
        } else if (!Type.assignable(target, value)) {
            reporter.report(DiagnosticCode.ASSIGN_TYPE, expr.span(), value, targetText, target);
        }
    }

    private void reportNoValue(Expr expr) {
        String name = expr instanceof Expr.Call call ? call.name()
                : expr instanceof Expr.MethodCall call ? call.method() : "this";
        reporter.report(DiagnosticCode.NO_VALUE, expr.span(), name);
    }

    private static String describeTarget(Expr target) {
        if (target instanceof Expr.Name name) {
            return "'" + name.name() + "'";
        }
        if (target instanceof Expr.Index index) {
            return "an element of " + describeTarget(index.target());
        }
        if (target instanceof Expr.Field field) {
            return "field '" + field.field() + "' of " + describeTarget(field.target());
        }
        return "this";
    }

    // ---- places: what may be written ----------------------------------------------------

    /** Checks that {@code target} may be written and returns its type. */
    private Type place(Expr target) {
        if (target instanceof Expr.Name name) {
            Type type = typeOf(name);
            Symbol symbol = analysis.symbol(name);
            if (symbol == null) {
                return Basic.ERROR;
            }
            switch (symbol.kind()) {
                case FLAG -> reporter.report(DiagnosticCode.FLAG_READ_ONLY, name.span(), name.name());
                case SHARED_SW -> reporter.report(DiagnosticCode.SW_WHOLE_WRITE, name.span(), name.name());
                case ENUM_CONSTANT -> reporter.report(DiagnosticCode.NOT_ASSIGNABLE, name.span(),
                        "the enum constant '" + name.name() + "'");
                default -> {
                    return type;
                }
            }
            return Basic.ERROR;
        }
        if (target instanceof Expr.Index index) {
            if (index.target() instanceof Expr.Name name && analysis.symbol(name) != null
                    && analysis.symbol(name).kind() == Symbol.Kind.SHARED_SW) {
                Type type = typeOf(index);
                if (Constants.isForeignSlot(index.index(), analysis, assigned)) {
                    reporter.report(DiagnosticCode.SW_FOREIGN_SLOT, index.index().span(), name.name(),
                            Constants.text(index.index()));
                }
                return type;
            }
            Type base = place(index.target());
            Type type = typeOf(index);
            return base == Basic.ERROR ? Basic.ERROR : type;
        }
        if (target instanceof Expr.Field field) {
            Type base = place(field.target());
            Type type = typeOf(field);
            return base == Basic.ERROR ? Basic.ERROR : type;
        }
        typeOf(target);
        String what = target instanceof Expr.Call || target instanceof Expr.MethodCall ? "the result of a call"
                : target instanceof Expr.IntLit || target instanceof Expr.FloatLit || target instanceof Expr.StringLit
                        || target instanceof Expr.BoolLit ? "a literal" : "the value of an expression";
        reporter.report(DiagnosticCode.NOT_ASSIGNABLE, target.span(), what);
        return Basic.ERROR;
    }

    private void collectAssigned(Item item) {
        if (item instanceof Item.FunDecl fun) {
            collectAssigned(fun.body());
        } else if (item instanceof Item.BlockDecl block) {
            collectAssigned(block.effect());
        }
    }

    private void collectAssigned(List<Stmt> body) {
        for (Stmt stmt : body) {
            if (stmt instanceof Stmt.Assign assign) {
                markAssigned(assign.target());
            } else if (stmt instanceof Stmt.Step step) {
                markAssigned(step.target());
            } else {
                Statements.bodies(stmt).forEach(this::collectAssigned);
            }
        }
    }

    private void markAssigned(Expr target) {
        if (target instanceof Expr.Name name && analysis.symbol(name) != null) {
            assigned.add(analysis.symbol(name));
        }
    }

    // ---- expressions --------------------------------------------------------------------

    private Type typeOf(Expr expr) {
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
            return callType(call);
        }
        if (expr instanceof Expr.MethodCall call) {
            return methodType(call, false);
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
    private Type value(Expr expr) {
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

    private Type binaryType(Expr.BinaryOp op, Span span, Type left, Type right, String symbol) {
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

    // ---- calls --------------------------------------------------------------------------

    /** A call in statement position: a mutating list method needs a writable list. */
    private void statementCall(Expr expr) {
        if (expr instanceof Expr.MethodCall call) {
            analysis.types.put(call, methodType(call, true));
        } else {
            typeOf(expr);
        }
    }

    private Type callType(Expr.Call call) {
        Object callee = analysis.callee(call);
        List<Type> args = call.args().stream().map(this::value).toList();
        if (callee instanceof FunctionSymbol target) {
            List<Type> params = target.params().stream().map(Symbol::type).toList();
            checkArguments(call, params, args);
            return target.result();
        }
        if (callee instanceof Builtin builtin) {
            return builtinType(call, builtin, args);
        }
        return Basic.ERROR;
    }

    private Type builtinType(Expr.Call call, Builtin builtin, List<Type> args) {
        switch (builtin) {
            case POINT -> {
                if (args.size() == 2 || args.size() == 3) {
                    checkArguments(call, List.<Type>of(Basic.FLOAT, Basic.FLOAT, Basic.FLOAT).subList(0, args.size()), args);
                } else {
                    reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), "point", "2 or 3 arguments", given(args.size()));
                }
                return Basic.POSITION;
            }
            case ABS, MIN, MAX -> {
                checkArguments(call, builtin.params(), args);
                if (args.contains(Basic.ERROR)) {
                    // Int or Float as its arguments are: unknown with one of them.
                    return Basic.ERROR;
                }
                return args.size() == builtin.params().size() && args.stream().allMatch(t -> t == Basic.INT)
                        ? Basic.INT : Basic.FLOAT;
            }
            case DO_REACH_AVOID, UNION, WITHIN -> {
                // Where an unsafe set is expected, the literal 0 stands for the empty set.
                List<Type> params = builtin.params();
                if (args.size() != params.size()) {
                    reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), builtin.starlName(),
                            arguments(params.size()), given(args.size()));
                    return builtin.result();
                }
                for (int i = 0; i < params.size(); i++) {
                    if (params.get(i) == Basic.OBSTACLES) {
                        expectUnsafeSet(call, i, args.get(i));
                    } else {
                        expectArgument(call, i, params.get(i), args.get(i), params.get(i).toString());
                    }
                }
                return builtin.result();
            }
            case LOG -> {
                if (args.size() != 1) {
                    reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), "log", "1 argument", given(args.size()));
                }
                return Basic.VOID;
            }
            default -> {
                checkArguments(call, builtin.params(), args);
                return builtin.result();
            }
        }
    }

    private void checkArguments(Expr.Call call, List<Type> params, List<Type> args) {
        if (params.size() != args.size()) {
            reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), call.name(), arguments(params.size()),
                    given(args.size()));
            return;
        }
        for (int i = 0; i < params.size(); i++) {
            expectArgument(call, i, params.get(i), args.get(i), params.get(i).toString());
        }
    }

    private void expectArgument(Expr.Call call, int i, Type param, Type arg, String expected) {
        if (!Type.assignable(param, arg)) {
            reporter.report(DiagnosticCode.ARGUMENT_TYPE, call.args().get(i).span(), i + 1, call.name(), expected, arg);
        }
    }

    private void expectUnsafeSet(Expr.Call call, int i, Type arg) {
        if (!isEmptySetLiteral(call.args().get(i)) && arg != Basic.OBSTACLES && arg != Basic.ERROR) {
            reporter.report(DiagnosticCode.ARGUMENT_TYPE, call.args().get(i).span(), i + 1, call.name(),
                    "Obstacles or 0", arg);
        }
    }

    /** The literal {@code 0}, which built-ins take for the empty unsafe set. */
    private static boolean isEmptySetLiteral(Expr expr) {
        return expr instanceof Expr.IntLit lit && lit.value() == 0;
    }

    private static String arguments(int count) {
        return count == 0 ? "no arguments" : count == 1 ? "1 argument" : count + " arguments";
    }

    private static String given(int count) {
        return count == 0 ? "none were" : count == 1 ? "1 was" : count + " were";
    }

    private Type methodType(Expr.MethodCall call, boolean statement) {
        boolean mutates = !call.method().equals("size");
        Type target = mutates && statement ? listPlace(call.target()) : value(call.target());
        List<Type> args = call.args().stream().map(this::value).toList();
        if (target == Basic.ERROR) {
            return Basic.ERROR;
        }
        if (!(target instanceof Type.ListOf list) || !LIST_METHODS.contains(call.method())) {
            reporter.reportSuggesting(DiagnosticCode.NO_SUCH_METHOD, call.span(),
                    () -> target instanceof Type.ListOf ? NearestName.among(call.method(), LIST_METHODS) : null,
                    target, call.method());
            return Basic.ERROR;
        }
        List<Type> params = switch (call.method()) {
            case "add" -> List.of(list.element());
            case "remove" -> List.<Type>of(Basic.INT);
            default -> List.of();
        };
        if (params.size() != args.size()) {
            reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), call.method(), arguments(params.size()),
                    given(args.size()));
        } else if (!params.isEmpty() && !Type.assignable(params.get(0), args.get(0))) {
            reporter.report(DiagnosticCode.ARGUMENT_TYPE, call.args().get(0).span(), 1, call.method(), params.get(0),
                    args.get(0));
        }
        return call.method().equals("size") ? Basic.INT : Basic.VOID;
    }

    /** The type of the list a mutating method changes, which must be writable. */
    private Type listPlace(Expr target) {
        Type type = place(target);
        if (type == Basic.ERROR) {
            return Basic.ERROR;
        }
        return type;
    }
}
