package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.List;
import org.starl.lang.ast.Expr;
import org.starl.lang.check.Analysis;
import org.starl.lang.check.Symbol;
import org.starl.lang.check.Type;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.gen.JavaModel.Call;
import org.starl.lang.gen.JavaModel.Name;

/**
 * Lowers places, what an assignment, a step or a list mutation writes: locals, parameters
 * and fields; a {@code sharedmw} variable; this robot's slot of a {@code sharedsw} one; an
 * element of a list; a field of a position. Lists and positions are values: writing into
 * a shared one copies it and writes the copy back, and {@code p.x = e} becomes
 * {@code p = p.withX(e)}.
 */
final class PlaceLowering {
    private final Analysis analysis;
    private final ExprLowering exprs;
    private final TypeMapping mapping;
    private final LocalNames locals;

    PlaceLowering(Analysis analysis, ExprLowering exprs, TypeMapping mapping, LocalNames locals) {
        this.analysis = analysis;
        this.exprs = exprs;
        this.mapping = mapping;
        this.locals = locals;
    }

    /** A place that can be written, with its indexes already lowered (once). */
    sealed interface Place {
    }

    /** A variable: local, parameter, field or sharedmw. */
    record VarPlace(Symbol symbol) implements Place {
    }

    /** This robot's slot of a sharedsw variable. */
    record SlotPlace(Symbol symbol, JavaModel.Expr index) implements Place {
    }

    /** An element of a list. */
    record ElementPlace(Place list, JavaModel.Expr index, String description, Type element) implements Place {
    }

    /** A field of a position. */
    record FieldPlace(Place position, String field) implements Place {
    }

    /** Lowers a place; indexes with calls in them go to temporaries in {@code pre}. */
    Place place(Expr target, List<JavaModel.Stmt> pre) {
        if (target instanceof Expr.Name name) {
            return new VarPlace(analysis.symbol(name));
        }
        if (target instanceof Expr.Field field) {
            return new FieldPlace(place(field.target(), pre), field.field());
        }
        Expr.Index index = (Expr.Index) target;
        JavaModel.Expr position = once(index.index(), pre);
        if (index.target() instanceof Expr.Name name && analysis.symbol(name).kind() == Symbol.Kind.SHARED_SW) {
            return new SlotPlace(analysis.symbol(name), position);
        }
        return new ElementPlace(place(index.target(), pre), position, ExprLowering.describe(index.target()),
                analysis.type(index));
    }

    /** An index evaluated once: as it is if it has no calls, else through a temporary. */
    private JavaModel.Expr once(Expr index, List<JavaModel.Stmt> pre) {
        JavaModel.Expr lowered = exprs.expr(index);
        if (pure(index)) {
            return lowered;
        }
        String temp = locals.claim("index");
        pre.add(new JavaModel.Local(JavaModel.Primitive.LONG, temp, lowered));
        return new Name(temp);
    }

    private static boolean pure(Expr expr) {
        if (expr instanceof Expr.Call || expr instanceof Expr.MethodCall) {
            return false;
        }
        if (expr instanceof Expr.Index index) {
            return pure(index.target()) && pure(index.index());
        }
        if (expr instanceof Expr.Field field) {
            return pure(field.target());
        }
        if (expr instanceof Expr.Unary unary) {
            return pure(unary.operand());
        }
        if (expr instanceof Expr.Binary binary) {
            return pure(binary.left()) && pure(binary.right());
        }
        return true;
    }

    /** The current value of {@code place}. */
    JavaModel.Expr read(Place place) {
        if (place instanceof VarPlace var) {
            return exprs.variable(var.symbol());
        }
        if (place instanceof SlotPlace slot) {
            return exprs.boxedResult(new Call(exprs.field(slot.symbol()), "get", List.of(slot.index())));
        }
        if (place instanceof ElementPlace element) {
            return exprs.boxedResult(exprs.builtin("at", read(element.list()), element.index(),
                    new JavaModel.StringLit(element.description())));
        }
        FieldPlace field = (FieldPlace) place;
        return new Call(read(field.position()), field.field(), List.of());
    }

    /** True if writing into {@code place} must copy and write back the whole shared value. */
    static boolean shared(Place place) {
        if (place instanceof VarPlace var) {
            return var.symbol().kind() == Symbol.Kind.SHARED_MW;
        }
        return place instanceof SlotPlace;
    }

    /** True if {@code place} is a variable that Java assigns in place: a local, a parameter or a field. */
    static boolean assignable(Place place) {
        return place instanceof VarPlace && !shared(place);
    }

    /** Writes {@code value} (already of the place's Java type, boxed if need be) into {@code place}. */
    void write(Place place, JavaModel.Expr value, List<JavaModel.Stmt> out) {
        if (place instanceof VarPlace var) {
            if (var.symbol().kind() == Symbol.Kind.SHARED_MW) {
                out.add(new JavaModel.ExprStmt(new Call(exprs.field(var.symbol()), "set", List.of(value))));
            } else {
                out.add(new JavaModel.ExprStmt(new JavaModel.Assign(exprs.variable(var.symbol()), value)));
            }
        } else if (place instanceof SlotPlace slot) {
            out.add(new JavaModel.ExprStmt(new Call(exprs.field(slot.symbol()), "set", List.of(slot.index(), value))));
        } else if (place instanceof ElementPlace element) {
            JavaModel.Expr description = new JavaModel.StringLit(element.description());
            if (!shared(element.list())) {
                out.add(new JavaModel.ExprStmt(exprs.builtin("setAt", read(element.list()), element.index(), value,
                        description)));
                return;
            }
            // A shared list is immutable: change a copy and write the copy back.
            Type listType = new Type.ListOf(element.element());
            String copy = locals.claim("copy");
            List<JavaModel.Stmt> block = new ArrayList<>();
            block.add(new JavaModel.Local(mapping.javaType(listType), copy, new JavaModel.New(JavaModel.Named.diamond("ArrayList"),
                    List.of(read(element.list())))));
            block.add(new JavaModel.ExprStmt(exprs.builtin("setAt", new Name(copy), element.index(), value, description)));
            write(element.list(), new Name(copy), block);
            out.add(new JavaModel.Block(block));
        } else {
            FieldPlace field = (FieldPlace) place;
            String with = "with" + JavaNames.capitalised(field.field());
            write(field.position(), new Call(read(field.position()), with,
                    List.of(exprs.unboxed(value, Basic.FLOAT))), out);
        }
    }

    /** The value of {@code expr} as the sink {@code place} of type {@code target} needs it. */
    JavaModel.Expr sinkValue(Place place, Expr expr, Type target) {
        if (place instanceof VarPlace var && var.symbol().kind() != Symbol.Kind.SHARED_MW) {
            return exprs.storedValue(expr, target);
        }
        if (place instanceof FieldPlace) {
            return exprs.expr(expr);
        }
        return exprs.boxedValue(expr, target);
    }

    /** A lowered {@code value} of type {@code from} as the sink {@code place} of type {@code target} needs it. */
    JavaModel.Expr sink(Place place, JavaModel.Expr value, Type from, Type target) {
        boolean generic = !(place instanceof VarPlace var && var.symbol().kind() != Symbol.Kind.SHARED_MW)
                && !(place instanceof FieldPlace);
        return exprs.converted(value, from, target, generic);
    }
}
