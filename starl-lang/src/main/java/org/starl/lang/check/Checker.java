package org.starl.lang.check;

import java.util.List;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.Stmt;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * The check stage: types every expression and reports every type error it finds, in one
 * run: assignments, operators, conditions, call arguments, returns, writes to read-only
 * values, writes to another robot's {@code sharedsw} slot, and statements that can never run.
 * An expression with an error gets the type {@link Basic#ERROR}, which is accepted
 * everywhere, so that one mistake is reported once. This class checks the items and the
 * statements; {@link ExprTypes} (with {@link CallTypes}) types the expressions and
 * {@link PlaceChecker} the places written.
 */
public final class Checker {
    private final Analysis analysis;
    private final Reporter reporter;
    private final ExprTypes exprs;
    private final PlaceChecker places;
    private FunctionSymbol function;

    private Checker(Analysis analysis, Reporter reporter) {
        this.analysis = analysis;
        this.reporter = reporter;
        this.exprs = new ExprTypes(analysis, reporter);
        this.places = new PlaceChecker(analysis, reporter, exprs);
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
        places.collectAssignedIn(items);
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
            expectAssignable(init, exprs.typeOf(init), symbol.type(), "'" + name + "'");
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
                exprs.typeOf(decl.init());
            }
        } else if (stmt instanceof Stmt.Assign assign) {
            assign(assign);
        } else if (stmt instanceof Stmt.Step step) {
            Type type = places.place(step.target());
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
            } else if (exprs.typeOf(expr) != Basic.ERROR || !(expr instanceof Expr.Name)) {
                // An unresolved name alone (a misspelt keyword, say) is reported as such, not again here.
                reporter.report(DiagnosticCode.NOT_A_STATEMENT, expr.span());
            }
        }
        return true;
    }

    private void assign(Stmt.Assign assign) {
        Type target = places.place(assign.target());
        Type value = exprs.typeOf(assign.value());
        Expr.BinaryOp op = assign.op().binary();
        if (op != null) {
            value = exprs.binaryType(op, assign.span(), target, value, assign.op().symbol());
        }
        expectAssignable(assign.value(), value, target, describeTarget(assign.target()));
    }

    private void foreach(Stmt.Foreach loop) {
        Type list = exprs.typeOf(loop.list());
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
                exprs.typeOf(ret.value());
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
        Type value = exprs.typeOf(ret.value());
        if (result == Basic.VOID) {
            reporter.report(DiagnosticCode.RETURN_UNEXPECTED_VALUE, ret.value().span(), function.name());
        } else if (value == Basic.VOID) {
            exprs.reportNoValue(ret.value());
        } else if (!Type.assignable(result, value)) {
            reporter.report(DiagnosticCode.RETURN_TYPE, ret.value().span(), function.name(), result, value);
        }
    }

    private void condition(Expr expr, String what) {
        Type type = exprs.typeOf(expr);
        if (type == Basic.VOID) {
            exprs.reportNoValue(expr);
        } else if (type != Basic.BOOL && type != Basic.ERROR) {
            reporter.report(DiagnosticCode.CONDITION_NOT_BOOL, expr.span(), what, type);
        }
    }

    private void bound(Expr expr, String which) {
        Type type = exprs.typeOf(expr);
        if (type == Basic.VOID) {
            exprs.reportNoValue(expr);
        } else if (type != Basic.INT && type != Basic.ERROR) {
            reporter.report(DiagnosticCode.LOOP_BOUND, expr.span(), which, type);
        }
    }

    private void expectAssignable(Expr expr, Type value, Type target, String targetText) {
        if (value == Basic.VOID) {
            exprs.reportNoValue(expr);
        } else if (!Type.assignable(target, value)) {
            reporter.report(DiagnosticCode.ASSIGN_TYPE, expr.span(), value, targetText, target);
        }
    }

    /** A call in statement position: a mutating list method needs a writable list. */
    private void statementCall(Expr expr) {
        if (expr instanceof Expr.MethodCall call) {
            boolean mutates = !call.method().equals("size");
            Type target = mutates ? places.place(call.target()) : exprs.value(call.target());
            analysis.types.put(call, exprs.calls().methodType(call, target));
        } else {
            exprs.typeOf(expr);
        }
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
}
