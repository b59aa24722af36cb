package org.starl.lang.gen;

import java.util.List;

/**
 * A cheap upper estimate of what generated code costs in a class file, to split a large
 * program before javac meets a limit of the class-file format: a method's bytecode may not
 * exceed 64 KB and a class's constant pool 65,535 entries. One unit stands for at most about
 * three bytes of bytecode and for at most one or two constant-pool entries: a literal or a
 * call weighs more than a local's name, a comparison (which compiles to a compare and
 * jumps) more than an addition.
 */
final class CodeSize {
    /** The most units one method may hold: about 20 KB of bytecode, a third of the limit. */
    static final int METHOD_BUDGET = 6_000;
    /** The most units one class may hold: well under the constant pool's 65,535 entries. */
    static final int CLASS_BUDGET = 30_000;

    private CodeSize() {
    }

    static int of(List<JavaModel.Stmt> stmts) {
        int size = 0;
        for (JavaModel.Stmt stmt : stmts) {
            size += of(stmt);
        }
        return size;
    }

    static int of(JavaModel.Stmt stmt) {
        if (stmt instanceof JavaModel.Located located) {
            return of(located.stmt());
        }
        if (stmt instanceof JavaModel.Local local) {
            return 2 + of(local.init());
        }
        if (stmt instanceof JavaModel.ExprStmt e) {
            return 1 + of(e.expr());
        }
        if (stmt instanceof JavaModel.If branch) {
            return 3 + of(branch.condition()) + of(branch.then())
                    + (branch.otherwise() == null ? 0 : of(branch.otherwise()));
        }
        if (stmt instanceof JavaModel.While loop) {
            return 3 + of(loop.condition()) + of(loop.body());
        }
        if (stmt instanceof JavaModel.CountedFor loop) {
            return 8 + of(loop.from()) + of(loop.to()) + of(loop.body());
        }
        if (stmt instanceof JavaModel.Foreach loop) {
            return 10 + of(loop.iterable()) + of(loop.body());
        }
        if (stmt instanceof JavaModel.Return ret) {
            return 1 + (ret.value() == null ? 0 : of(ret.value()));
        }
        if (stmt instanceof JavaModel.Block block) {
            return of(block.body());
        }
        if (stmt instanceof JavaModel.Switch select) {
            int size = 10 + of(select.selector());
            for (JavaModel.Expr value : select.cases()) {
                size += 3 + of(value);
            }
            return size;
        }
        return 0;
    }

    static int of(JavaModel.Expr expr) {
        if (expr instanceof JavaModel.BoolLit || expr instanceof JavaModel.NullLit) {
            return 1;
        }
        if (expr instanceof JavaModel.Literal) {
            // A number or a string: a constant-pool entry, or a push of more than one byte.
            return 2;
        }
        if (expr instanceof JavaModel.Name || expr instanceof JavaModel.This) {
            return 1;
        }
        if (expr instanceof JavaModel.TableValue) {
            return 4;
        }
        if (expr instanceof JavaModel.Select select) {
            return 3 + of(select.target());
        }
        if (expr instanceof JavaModel.Call call) {
            int size = 4 + (call.target() == null ? 0 : of(call.target()));
            for (JavaModel.Expr arg : call.args()) {
                size += 1 + of(arg);
            }
            return size;
        }
        if (expr instanceof JavaModel.SuperCall call) {
            int size = 4;
            for (JavaModel.Expr arg : call.args()) {
                size += 1 + of(arg);
            }
            return size;
        }
        if (expr instanceof JavaModel.New created) {
            int size = 5;
            for (JavaModel.Expr arg : created.args()) {
                size += 1 + of(arg);
            }
            return size;
        }
        if (expr instanceof JavaModel.Binary binary) {
            int own = binary.op().jumps() ? 4 : 1;
            return own + of(binary.left()) + of(binary.right());
        }
        if (expr instanceof JavaModel.Unary unary) {
            return 3 + of(unary.operand());
        }
        if (expr instanceof JavaModel.Cast cast) {
            return 1 + of(cast.operand());
        }
        if (expr instanceof JavaModel.Assign assign) {
            return 2 + of(assign.target()) + of(assign.value());
        }
        if (expr instanceof JavaModel.Postfix postfix) {
            return 3 + of(postfix.operand());
        }
        // A method reference: an invokedynamic and its bootstrap arguments.
        return 8;
    }
}
