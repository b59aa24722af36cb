package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.Call;

/**
 * Cuts a body too large for one method into methods of a frame class whose fields are the
 * body's locals (all of them, each with a name of its own, so that any statement list can
 * move into a method of its own: no Java local of an enclosing statement is left for it to
 * see). A nested body too large for a method (a loop's, a branch's) becomes calls of
 * {@code inner1()}, {@code inner2()} ...; the top-level statements are what the caller packs
 * into {@code part1()}, {@code part2()} .... Where the body returns, a return has set
 * {@code returned}, and each call of a part is followed by a check of it.
 */
final class BodyParts {
    /** A top-level statement, rewritten, with the inner methods its nested bodies went to and what all cost. */
    record Piece(JavaModel.Stmt stmt, List<JavaModel.Method> methods, int size) {
    }

    private final Set<String> hoisted;
    private final boolean returns;
    private int inner;

    /**
     * @param hoisted the Java names of the locals that are fields of the frame
     * @param returns whether the body holds a return (already storing its value, see {@link ItemLowering})
     */
    BodyParts(Set<String> hoisted, boolean returns) {
        this.hoisted = hoisted;
        this.returns = returns;
    }

    List<Piece> pieces(List<JavaModel.Stmt> body) {
        List<Piece> pieces = new ArrayList<>();
        for (JavaModel.Stmt stmt : body) {
            List<JavaModel.Method> methods = new ArrayList<>();
            JavaModel.Stmt rewritten = rewrite(stmt, methods);
            int size = CodeSize.of(rewritten);
            for (JavaModel.Method method : methods) {
                size += 4 + CodeSize.of(method.body());
            }
            pieces.add(new Piece(rewritten, methods, size));
        }
        return pieces;
    }

    /** The call of part method {@code name}, and the check after it if the body returns. */
    List<JavaModel.Stmt> call(String name, JavaModel.Stmt leave) {
        List<JavaModel.Stmt> call = new ArrayList<>();
        call.add(new JavaModel.ExprStmt(new Call(null, name, List.of())));
        if (returns) {
            call.add(new JavaModel.If(new Name("returned"), List.of(leave), null));
        }
        return call;
    }

    private JavaModel.Stmt rewrite(JavaModel.Stmt stmt, List<JavaModel.Method> sink) {
        if (stmt instanceof JavaModel.Located located) {
            return new JavaModel.Located(located.line(), rewrite(located.stmt(), sink));
        }
        if (stmt instanceof JavaModel.Local local && hoisted.contains(local.name())) {
            return new JavaModel.ExprStmt(new JavaModel.Assign(new Name(local.name()), local.init()));
        }
        if (stmt instanceof JavaModel.If branch) {
            return new JavaModel.If(branch.condition(), nested(branch.then(), sink),
                    branch.otherwise() == null ? null : nested(branch.otherwise(), sink));
        }
        if (stmt instanceof JavaModel.While loop) {
            return new JavaModel.While(loop.condition(), nested(loop.body(), sink));
        }
        if (stmt instanceof JavaModel.CountedFor loop) {
            // The loop variable is a field: set it, fix the bound (in that order, as the for
            // loop does), and count in a while loop, whose body may then be a call.
            List<JavaModel.Stmt> body = new ArrayList<>(nested(loop.body(), sink));
            body.add(new JavaModel.ExprStmt(new JavaModel.Postfix(new Name(loop.var()), true)));
            return new JavaModel.Block(List.of(
                    new JavaModel.ExprStmt(new JavaModel.Assign(new Name(loop.var()), loop.from())),
                    new JavaModel.Local(JavaModel.Primitive.LONG, loop.end(), loop.to()),
                    new JavaModel.While(new JavaModel.Binary(JavaModel.BinaryOp.LESS_EQUAL, new Name(loop.var()),
                            new Name(loop.end())), body)));
        }
        if (stmt instanceof JavaModel.Foreach loop) {
            List<JavaModel.Stmt> body = new ArrayList<>();
            String var = loop.var();
            List<JavaModel.Stmt> rest = loop.body();
            if (hoisted.contains(var)) {
                // The loop's own variable is a Java local: the first statement hands its value to the field.
                var = var + "Each";
                body.add(new JavaModel.ExprStmt(new JavaModel.Assign(new Name(loop.var()), new Name(var))));
            } else {
                // A list variable's loop walks a temporary; the first statement copies it into the field.
                body.add(rewrite(rest.get(0), sink));
                rest = rest.subList(1, rest.size());
            }
            body.addAll(nested(rest, sink));
            return new JavaModel.Foreach(loop.type(), var, loop.iterable(), body);
        }
        if (stmt instanceof JavaModel.Block block) {
            List<JavaModel.Stmt> body = new ArrayList<>();
            for (JavaModel.Stmt inside : block.body()) {
                body.add(rewrite(inside, sink));
            }
            return new JavaModel.Block(body);
        }
        return stmt;
    }

    /** A nested body, rewritten; as calls of inner methods if it is too large for its method. */
    private List<JavaModel.Stmt> nested(List<JavaModel.Stmt> body, List<JavaModel.Method> sink) {
        List<JavaModel.Stmt> rewritten = new ArrayList<>();
        for (JavaModel.Stmt stmt : body) {
            rewritten.add(rewrite(stmt, sink));
        }
        if (CodeSize.of(rewritten) <= CodeSize.METHOD_BUDGET / 4) {
            return rewritten;
        }
        List<JavaModel.Stmt> calls = new ArrayList<>();
        for (List<JavaModel.Stmt> share : ProgramParts.pack(rewritten, CodeSize.METHOD_BUDGET)) {
            String name = "inner" + ++inner;
            sink.add(new JavaModel.Method(null, false, JavaModel.Modifiers.NONE, JavaModel.Primitive.VOID, name, List.of(),
                    share));
            calls.addAll(call(name, new JavaModel.Return(null)));
        }
        return calls;
    }

    /** True if {@code stmt} holds a return statement. */
    static boolean returns(JavaModel.Stmt stmt) {
        return !storingReturns(stmt).equals(stmt);
    }

    /** {@code stmt} with every {@code return v;} in it made {@code result = v; returned = true; return;}. */
    static JavaModel.Stmt storingReturns(JavaModel.Stmt stmt) {
        if (stmt instanceof JavaModel.Located located) {
            return new JavaModel.Located(located.line(), storingReturns(located.stmt()));
        }
        if (stmt instanceof JavaModel.Return ret) {
            List<JavaModel.Stmt> stored = new ArrayList<>();
            if (ret.value() != null) {
                stored.add(new JavaModel.ExprStmt(new JavaModel.Assign(new Name("result"), ret.value())));
            }
            stored.add(new JavaModel.ExprStmt(new JavaModel.Assign(new Name("returned"), new JavaModel.BoolLit(true))));
            stored.add(new JavaModel.Return(null));
            return new JavaModel.Block(stored);
        }
        if (stmt instanceof JavaModel.If branch) {
            return new JavaModel.If(branch.condition(), storingReturns(branch.then()),
                    branch.otherwise() == null ? null : storingReturns(branch.otherwise()));
        }
        if (stmt instanceof JavaModel.While loop) {
            return new JavaModel.While(loop.condition(), storingReturns(loop.body()));
        }
        if (stmt instanceof JavaModel.CountedFor loop) {
            return new JavaModel.CountedFor(loop.var(), loop.from(), loop.end(), loop.to(), storingReturns(loop.body()));
        }
        if (stmt instanceof JavaModel.Foreach loop) {
            return new JavaModel.Foreach(loop.type(), loop.var(), loop.iterable(), storingReturns(loop.body()));
        }
        if (stmt instanceof JavaModel.Block block) {
            return new JavaModel.Block(storingReturns(block.body()));
        }
        return stmt;
    }

    static List<JavaModel.Stmt> storingReturns(List<JavaModel.Stmt> stmts) {
        List<JavaModel.Stmt> result = new ArrayList<>(stmts.size());
        for (JavaModel.Stmt stmt : stmts) {
            result.add(storingReturns(stmt));
        }
        return result;
    }
}
