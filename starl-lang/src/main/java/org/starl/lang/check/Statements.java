package org.starl.lang.check;

import java.util.ArrayList;
import java.util.List;
import org.starl.lang.ast.Stmt;

/** Walking helpers over statements. */
final class Statements {
    private Statements() {
    }

    /** The statement lists nested directly in {@code stmt}: branches and loop bodies. */
    static List<List<Stmt>> bodies(Stmt stmt) {
        if (stmt instanceof Stmt.If branches) {
            List<List<Stmt>> bodies = new ArrayList<>();
            branches.branches().forEach(branch -> bodies.add(branch.body()));
            if (branches.otherwise() != null) {
                bodies.add(branches.otherwise());
            }
            return bodies;
        }
        if (stmt instanceof Stmt.For loop) {
            return List.of(loop.body());
        }
        if (stmt instanceof Stmt.Foreach loop) {
            return List.of(loop.body());
        }
        if (stmt instanceof Stmt.While loop) {
            return List.of(loop.body());
        }
        return List.of();
    }
}
