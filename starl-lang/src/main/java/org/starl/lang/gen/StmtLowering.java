package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.List;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.Stmt;
import org.starl.lang.check.Analysis;
import org.starl.lang.check.FunctionSymbol;
import org.starl.lang.check.Symbol;
import org.starl.lang.check.Type;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.Named;
import org.starl.lang.gen.PlaceLowering.Place;
import org.starl.lang.gen.PlaceLowering.VarPlace;

/**
 * Lowers StarL statements, each Java statement located at the StarL line it came from:
 * locals, assignments and steps (through {@link PlaceLowering}), branches, loops, returns
 * and list mutations. A loop over a list that its body changes walks a copy.
 */
final class StmtLowering {
    private final Analysis analysis;
    private final ExprLowering exprs;
    private final PlaceLowering places;
    private final TypeMapping mapping;
    private final LocalNames locals;
    /** The function whose body is lowered; null in a block. */
    private FunctionSymbol function;

    StmtLowering(Analysis analysis, ExprLowering exprs, PlaceLowering places, TypeMapping mapping, LocalNames locals) {
        this.analysis = analysis;
        this.exprs = exprs;
        this.places = places;
        this.mapping = mapping;
        this.locals = locals;
    }

    /** Lowers the body of {@code function} next (null for a block's effect): its returns return its result type. */
    void within(FunctionSymbol function) {
        this.function = function;
    }

    /** Lowers a body in a scope of its own. */
    List<JavaModel.Stmt> body(List<Stmt> stmts) {
        List<JavaModel.Stmt> out = new ArrayList<>();
        locals.push();
        for (Stmt stmt : stmts) {
            stmt(stmt, out);
        }
        locals.pop();
        return out;
    }

    /** Lowers one statement into {@code out}, each Java statement it becomes located at its StarL line. */
    private void stmt(Stmt stmt, List<JavaModel.Stmt> out) {
        int from = out.size();
        lowered(stmt, out);
        int line = lineOf(stmt);
        for (int i = from; i < out.size(); i++) {
            out.set(i, new JavaModel.Located(line, out.get(i)));
        }
    }

    /** The line a run-time error in {@code stmt} is reported at: an assignment's is its target's, not its operator's. */
    private static int lineOf(Stmt stmt) {
        if (stmt instanceof Stmt.Assign assign) {
            return assign.target().span().line();
        }
        if (stmt instanceof Stmt.Step step) {
            return step.target().span().line();
        }
        return stmt.span().line();
    }

    private void lowered(Stmt stmt, List<JavaModel.Stmt> out) {
        if (stmt instanceof Item.VarDecl decl) {
            Symbol symbol = analysis.declared(decl);
            String name = locals.declare(symbol);
            JavaModel.Expr init = decl.init() == null ? mapping.zero(symbol.type())
                    : exprs.storedValue(decl.init(), symbol.type());
            out.add(new JavaModel.Local(mapping.javaType(symbol.type()), name, init));
        } else if (stmt instanceof Stmt.Assign assign) {
            assign(assign, out);
        } else if (stmt instanceof Stmt.Step step) {
            step(step, out);
        } else if (stmt instanceof Stmt.If branches) {
            out.add(ifChain(branches, 0));
        } else if (stmt instanceof Stmt.For loop) {
            JavaModel.Expr from = exprs.expr(loop.from());
            JavaModel.Expr to = exprs.expr(loop.to());
            locals.push();
            String var = locals.declare(analysis.declared(loop));
            // The upper bound is evaluated once, before the first iteration.
            String end = locals.claim(var + "End");
            List<JavaModel.Stmt> body = body(loop.body());
            locals.pop();
            out.add(new JavaModel.CountedFor(var, from, end, to, body));
        } else if (stmt instanceof Stmt.Foreach loop) {
            foreach(loop, out);
        } else if (stmt instanceof Stmt.While loop) {
            Boolean constant = analysis.constantCondition(loop);
            if (Boolean.FALSE.equals(constant)) {
                // Java rejects a loop that can never run; it is left out.
                out.add(new JavaModel.Comment("while " + "loop of line " + loop.span().line() + " never runs"));
                return;
            }
            JavaModel.Expr condition = Boolean.TRUE.equals(constant) ? new JavaModel.BoolLit(true) : exprs.expr(loop.condition());
            out.add(new JavaModel.While(condition, body(loop.body())));
        } else if (stmt instanceof Stmt.Return ret) {
            out.add(new JavaModel.Return(ret.value() == null ? null : exprs.storedValue(ret.value(), function.result())));
        } else if (stmt instanceof Stmt.ExprStmt exprStmt) {
            if (exprStmt.expr() instanceof Expr.MethodCall call && !call.method().equals("size")) {
                listMutation(call, out);
            } else {
                out.add(new JavaModel.ExprStmt(exprs.expr(exprStmt.expr())));
            }
        }
    }

    private JavaModel.If ifChain(Stmt.If branches, int from) {
        Stmt.Branch branch = branches.branches().get(from);
        JavaModel.Expr condition = exprs.expr(branch.condition());
        List<JavaModel.Stmt> then = body(branch.body());
        List<JavaModel.Stmt> otherwise = null;
        if (from + 1 < branches.branches().size()) {
            // An elseif is located at its own line.
            otherwise = List.of(new JavaModel.Located(branches.branches().get(from + 1).condition().span().line(),
                    ifChain(branches, from + 1)));
        } else if (branches.otherwise() != null) {
            otherwise = body(branches.otherwise());
        }
        return new JavaModel.If(condition, then, otherwise);
    }

    private void foreach(Stmt.Foreach loop, List<JavaModel.Stmt> out) {
        JavaModel.Expr list = exprs.expr(loop.list());
        // Iterate over a copy if the body changes the list it walks.
        if (loop.list() instanceof Expr.Name name && mutates(loop.body(), analysis.symbol(name))) {
            list = new JavaModel.New(Named.diamond("ArrayList"), List.of(list));
            mapping.require("java.util.ArrayList");
        }
        locals.push();
        Symbol var = analysis.declared(loop);
        if (var.type() instanceof Type.ListOf) {
            // The slots of a sharedsw list variable are shared lists; the loop variable is a local copy.
            String each = locals.claim("each");
            String name = locals.declare(var);
            List<JavaModel.Stmt> body = new ArrayList<>();
            body.add(new JavaModel.Local(mapping.javaType(var.type()), name,
                    new JavaModel.New(Named.diamond("ArrayList"), List.of(new Name(each)))));
            body.addAll(body(loop.body()));
            locals.pop();
            out.add(new JavaModel.Foreach(mapping.boxedType(var.type()), each, list, body));
            return;
        }
        String name = locals.declare(var);
        List<JavaModel.Stmt> body = body(loop.body());
        locals.pop();
        out.add(new JavaModel.Foreach(mapping.javaType(var.type()), name, list, body));
    }

    private boolean mutates(List<Stmt> body, Symbol list) {
        for (Stmt stmt : body) {
            if (stmt instanceof Stmt.ExprStmt e && e.expr() instanceof Expr.MethodCall call
                    && call.target() instanceof Expr.Name target && analysis.symbol(target) == list) {
                return true;
            }
            if (stmt instanceof Stmt.ExprStmt e && e.expr() instanceof Expr.Call call
                    && analysis.callee(call) instanceof FunctionSymbol) {
                return true;
            }
            if (stmt instanceof Stmt.Assign assign && assign.target() instanceof Expr.Name target
                    && analysis.symbol(target) == list) {
                return true;
            }
            for (List<Stmt> inner : stmt.bodies()) {
                if (mutates(inner, list)) {
                    return true;
                }
            }
        }
        return false;
    }

    // ---- writes: assignments, steps, list mutations --------------------------------------

    private void assign(Stmt.Assign assign, List<JavaModel.Stmt> out) {
        List<JavaModel.Stmt> pre = new ArrayList<>();
        locals.push();
        Place place = places.place(assign.target(), pre);
        Type targetType = analysis.type(assign.target());
        Type valueType = analysis.type(assign.value());
        List<JavaModel.Stmt> stmts = new ArrayList<>(pre);
        if (assign.op() == Stmt.AssignOp.ASSIGN) {
            places.write(place, places.sinkValue(place, assign.value(), targetType), stmts);
        } else if (place instanceof VarPlace var && PlaceLowering.assignable(place)
                && !isIntDivision(assign, targetType, valueType)) {
            JavaModel.Expr value = exprs.operand(assign.value(), targetType);
            if (targetType == Basic.STRING) {
                value = exprs.text(value, valueType);
            }
            stmts.add(new JavaModel.ExprStmt(new JavaModel.Assign(exprs.variable(var.symbol()),
                    ExprLowering.operator(assign.op().binary()), value)));
        } else {
            JavaModel.Expr combined = exprs.binary(assign.op().binary(), places.read(place), targetType,
                    exprs.operand(assign.value(), targetType), valueType);
            places.write(place, places.sink(place, combined, resultType(assign.op().binary(), targetType, valueType),
                    targetType), stmts);
        }
        locals.pop();
        emit(stmts, pre, out);
    }

    private static boolean isIntDivision(Stmt.Assign assign, Type target, Type value) {
        return assign.op() == Stmt.AssignOp.DIVIDE && target == Basic.INT && value == Basic.INT;
    }

    private static Type resultType(Expr.BinaryOp op, Type left, Type right) {
        if (left == Basic.STRING || right == Basic.STRING) {
            return Basic.STRING;
        }
        return left == Basic.INT && right == Basic.INT ? Basic.INT : Basic.FLOAT;
    }

    private void step(Stmt.Step step, List<JavaModel.Stmt> out) {
        List<JavaModel.Stmt> pre = new ArrayList<>();
        locals.push();
        Place place = places.place(step.target(), pre);
        Type type = analysis.type(step.target());
        List<JavaModel.Stmt> stmts = new ArrayList<>(pre);
        if (place instanceof VarPlace var && PlaceLowering.assignable(place)) {
            stmts.add(new JavaModel.ExprStmt(new JavaModel.Postfix(exprs.variable(var.symbol()), step.increment())));
        } else {
            JavaModel.Expr one = type == Basic.INT ? new JavaModel.LongLit(1) : new JavaModel.WholeDoubleLit(1);
            JavaModel.Expr next = new JavaModel.Binary(step.increment() ? JavaModel.BinaryOp.ADD : JavaModel.BinaryOp.SUBTRACT,
                    places.read(place), one);
            places.write(place, places.sink(place, next, type, type), stmts);
        }
        locals.pop();
        emit(stmts, pre, out);
    }

    /** Adds {@code stmts} to {@code out}, in a block of their own if they declared temporaries. */
    private static void emit(List<JavaModel.Stmt> stmts, List<JavaModel.Stmt> pre, List<JavaModel.Stmt> out) {
        if (pre.isEmpty()) {
            out.addAll(stmts);
        } else {
            out.add(new JavaModel.Block(stmts));
        }
    }

    private void listMutation(Expr.MethodCall call, List<JavaModel.Stmt> out) {
        List<JavaModel.Stmt> pre = new ArrayList<>();
        locals.push();
        Place place = places.place(call.target(), pre);
        Type.ListOf type = (Type.ListOf) analysis.type(call.target());
        List<JavaModel.Stmt> stmts = new ArrayList<>(pre);
        JavaModel.Expr description = new JavaModel.StringLit(ExprLowering.describe(call.target()));
        if (!PlaceLowering.shared(place)) {
            stmts.add(new JavaModel.ExprStmt(mutation(call, places.read(place), type, description)));
        } else if (call.method().equals("clear")) {
            places.write(place, new JavaModel.New(Named.diamond("ArrayList"), List.of()), stmts);
        } else {
            String copy = locals.claim("copy");
            List<JavaModel.Stmt> block = new ArrayList<>();
            block.add(new JavaModel.Local(mapping.javaType(type), copy,
                    new JavaModel.New(Named.diamond("ArrayList"), List.of(places.read(place)))));
            block.add(new JavaModel.ExprStmt(mutation(call, new Name(copy), type, description)));
            places.write(place, new Name(copy), block);
            stmts.add(new JavaModel.Block(block));
        }
        locals.pop();
        emit(stmts, pre, out);
    }

    private JavaModel.Expr mutation(Expr.MethodCall call, JavaModel.Expr list, Type.ListOf type,
                                    JavaModel.Expr description) {
        return switch (call.method()) {
            case "add" -> new JavaModel.Call(list, "add", List.of(exprs.boxedValue(call.args().get(0), type.element())));
            case "remove" -> exprs.builtin("removeAt", list, exprs.expr(call.args().get(0)), description);
            default -> new JavaModel.Call(list, "clear", List.of());
        };
    }
}
