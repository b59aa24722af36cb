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
import org.starl.lang.diag.Reporter;

/**
 * Checks the places a program writes, for the {@link Checker}: a flag, an enum constant, a
 * whole {@code sharedsw} variable, a call's result or a literal cannot be written, and a
 * robot may write only its own {@code sharedsw} slot.
 */
final class PlaceChecker {
    private final Analysis analysis;
    private final Reporter reporter;
    private final ExprTypes exprs;
    /** Symbols assigned somewhere: a variable initialised with getId() is the robot's id only if it is not. */
    private final Set<Symbol> assigned = Collections.newSetFromMap(new IdentityHashMap<>());

    PlaceChecker(Analysis analysis, Reporter reporter, ExprTypes exprs) {
        this.analysis = analysis;
        this.reporter = reporter;
        this.exprs = exprs;
    }

    /** Checks that {@code target} may be written and returns its type. */
    Type place(Expr target) {
        if (target instanceof Expr.Name name) {
            Type type = exprs.typeOf(name);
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
                Type type = exprs.typeOf(index);
                if (Constants.isForeignSlot(index.index(), analysis, assigned)) {
                    reporter.report(DiagnosticCode.SW_FOREIGN_SLOT, index.index().span(), name.name(),
                            Constants.text(index.index()));
                }
                return type;
            }
            Type base = place(index.target());
            Type type = exprs.typeOf(index);
            return base == Basic.ERROR ? Basic.ERROR : type;
        }
        if (target instanceof Expr.Field field) {
            Type base = place(field.target());
            Type type = exprs.typeOf(field);
            return base == Basic.ERROR ? Basic.ERROR : type;
        }
        exprs.typeOf(target);
        String what = target instanceof Expr.Call || target instanceof Expr.MethodCall ? "the result of a call"
                : target instanceof Expr.IntLit || target instanceof Expr.FloatLit || target instanceof Expr.StringLit
                        || target instanceof Expr.BoolLit ? "a literal" : "the value of an expression";
        reporter.report(DiagnosticCode.NOT_ASSIGNABLE, target.span(), what);
        return Basic.ERROR;
    }

    /** Notes the variables that the items' bodies assign, before any is checked. */
    void collectAssignedIn(List<Item> items) {
        items.forEach(this::collectAssigned);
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
                stmt.bodies().forEach(this::collectAssigned);
            }
        }
    }

    private void markAssigned(Expr target) {
        if (target instanceof Expr.Name name && analysis.symbol(name) != null) {
            assigned.add(analysis.symbol(name));
        }
    }
}
