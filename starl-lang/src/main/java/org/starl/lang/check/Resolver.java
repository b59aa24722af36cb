package org.starl.lang.check;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.Program;
import org.starl.lang.ast.Stmt;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.NearestName;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * The resolve stage: binds every name to its declaration and every call to its function,
 * and turns written types into {@link Type}s ({@link TypeResolver}), after a first pass
 * that declares the top-level names ({@link TopLevelNames}). Reports undeclared and
 * duplicate names, uses before declaration, unknown types and declarations in places the
 * language does not allow.
 *
 * <p>Values, functions and blocks have separate name spaces (a block {@code wait()} and an
 * enum constant {@code wait} coexist). Top-level values are visible everywhere except in the
 * initialisers of top-level variables declared above them; locals are visible from their
 * declaration to the end of the enclosing body.
 *
 * <p>The checker runs after this stage even if it reported errors, so what this stage leaves
 * is what the checker judges: a declaration refused for its name (a built-in's) still binds
 * the program's uses of that name, and a name declared twice at the top level binds none of
 * its uses, which then have the error type, as an undeclared name has. So the checker never
 * reports what only follows from a name error.
 */
public final class Resolver {
    /** What a statement made of one name may have meant but misspelt. */
    private static final List<String> STATEMENT_KEYWORDS = List.of("return", "end", "else");

    private final Reporter reporter;
    private final Analysis analysis;
    private final TypeResolver types;
    private final TopLevelNames topLevel;
    private final Map<String, Symbol> flags;
    private final Map<String, Symbol> globals;
    private final Map<String, FunctionSymbol> functions;
    private final Deque<Map<String, Symbol>> scopes = new ArrayDeque<>();
    /** While resolving a top-level initialiser, the index of its item; otherwise -1. */
    private int initialiserOf = -1;
    /** The first declaration of each local name in the body being resolved. */
    private Map<String, Span> bodyLocals = Map.of();
    /** The name being resolved if it is a whole statement; null otherwise. */
    private Expr.Name statementName;

    private Resolver(Program program, Reporter reporter) {
        this.reporter = reporter;
        this.analysis = new Analysis(program, reporter.source().text().length());
        this.types = new TypeResolver(reporter);
        this.topLevel = new TopLevelNames(analysis, reporter, types);
        this.flags = topLevel.flags();
        this.globals = topLevel.globals();
        this.functions = topLevel.functions();
    }

    /** Resolves {@code program}; the result is complete only if no error was reported. */
    public static Analysis resolve(Program program, Reporter reporter) {
        Resolver resolver = new Resolver(program, reporter);
        resolver.topLevel.declareAll();
        resolver.resolveBodies();
        resolver.analysis.enums = resolver.types.enums();
        return resolver.analysis;
    }

    // ---- bodies -------------------------------------------------------------------------

    private void resolveBodies() {
        List<Item> items = analysis.program.items();
        for (int i = 0; i < items.size(); i++) {
            Item item = items.get(i);
            if (item instanceof Item.VarDecl decl) {
                initialiser(decl.init(), i);
            } else if (item instanceof Item.SharedDecl decl) {
                initialiser(decl.init(), i);
            } else if (item instanceof Item.FunDecl decl) {
                function(decl);
            } else if (item instanceof Item.BlockDecl decl) {
                block(decl);
            }
        }
    }

    private void initialiser(Expr init, int order) {
        if (init != null) {
            initialiserOf = order;
            expr(init);
            initialiserOf = -1;
        }
    }

    private void function(Item.FunDecl decl) {
        bodyLocals = localsOf(decl.body());
        Map<String, Symbol> params = new LinkedHashMap<>();
        for (Symbol param : analysis.functions.get(decl).params()) {
            params.putIfAbsent(param.name(), param);
            warnIfHiding(param);
        }
        scopes.push(params);
        body(decl.body());
        scopes.pop();
    }

    private void block(Item.BlockDecl decl) {
        bodyLocals = Map.of();
        expr(decl.guard());
        bodyLocals = localsOf(decl.effect());
        body(decl.effect());
    }

    private void body(List<Stmt> stmts) {
        scopes.push(new LinkedHashMap<>());
        for (Stmt stmt : stmts) {
            stmt(stmt);
        }
        scopes.pop();
    }

    private void stmt(Stmt stmt) {
        if (stmt instanceof Item.VarDecl decl) {
            if (decl.init() != null) {
                expr(decl.init());
            }
            declareLocal(decl, decl.name(), decl.span(), types.localType(decl.type(), "a local variable"));
        } else if (stmt instanceof Item.SharedDecl decl) {
            reporter.report(DiagnosticCode.SHARED_NOT_TOP_LEVEL, decl.span(), decl.name());
            if (decl.init() != null) {
                expr(decl.init());
            }
            declareLocal(decl, decl.name(), decl.span(), Type.Basic.ERROR);
        } else if (stmt instanceof Stmt.Assign assign) {
            expr(assign.target());
            expr(assign.value());
        } else if (stmt instanceof Stmt.Step step) {
            expr(step.target());
        } else if (stmt instanceof Stmt.If branches) {
            for (Stmt.Branch branch : branches.branches()) {
                expr(branch.condition());
                body(branch.body());
            }
            if (branches.otherwise() != null) {
                body(branches.otherwise());
            }
        } else if (stmt instanceof Stmt.For loop) {
            expr(loop.from());
            expr(loop.to());
            scopes.push(new LinkedHashMap<>());
            declareLocal(loop, loop.var(), loop.varSpan(), Type.Basic.INT);
            body(loop.body());
            scopes.pop();
        } else if (stmt instanceof Stmt.Foreach loop) {
            expr(loop.list());
            scopes.push(new LinkedHashMap<>());
            // The element type is known once the checker has typed the list.
            declareLocal(loop, loop.var(), loop.varSpan(), null);
            body(loop.body());
            scopes.pop();
        } else if (stmt instanceof Stmt.While loop) {
            expr(loop.condition());
            body(loop.body());
        } else if (stmt instanceof Stmt.Return ret) {
            if (ret.value() != null) {
                expr(ret.value());
            }
        } else if (stmt instanceof Stmt.ExprStmt exprStmt) {
            if (exprStmt.expr() instanceof Expr.Name alone) {
                // A statement of one name may be a misspelt keyword ('retrun').
                statementName = alone;
            }
            expr(exprStmt.expr());
            statementName = null;
        }
    }

    private void declareLocal(Object decl, String name, Span span, Type type) {
        Symbol symbol = new Symbol(Symbol.Kind.LOCAL, name, span, type, false);
        analysis.declared.put(decl, symbol);
        for (Map<String, Symbol> scope : scopes) {
            Symbol before = scope.get(name);
            if (before != null) {
                reporter.report(DiagnosticCode.DUPLICATE, span, name, before.span().line());
                scopes.peek().put(name, symbol);
                return;
            }
        }
        if (flags.containsKey(name)) {
            reporter.report(DiagnosticCode.BUILTIN_REDECLARED, span, name, "flag");
        } else {
            warnIfHiding(symbol);
        }
        scopes.peek().put(name, symbol);
    }

    private void warnIfHiding(Symbol local) {
        Symbol global = globals.get(local.name());
        if (global != null) {
            String noun = global.kind().description().substring(global.kind().description().indexOf(' ') + 1);
            reporter.report(DiagnosticCode.HIDES_GLOBAL, local.span(), local.name(), noun, global.span().line());
        }
    }

    // ---- expressions --------------------------------------------------------------------

    private void expr(Expr expr) {
        if (expr instanceof Expr.Name name) {
            name(name);
        } else if (expr instanceof Expr.Call call) {
            call(call);
            call.args().forEach(this::expr);
        } else if (expr instanceof Expr.MethodCall call) {
            expr(call.target());
            call.args().forEach(this::expr);
        } else if (expr instanceof Expr.Index index) {
            expr(index.target());
            expr(index.index());
        } else if (expr instanceof Expr.Field field) {
            expr(field.target());
        } else if (expr instanceof Expr.Unary unary) {
            expr(unary.operand());
        } else if (expr instanceof Expr.Binary binary) {
            expr(binary.left());
            expr(binary.right());
        }
    }

    private void name(Expr.Name name) {
        Symbol symbol = lookup(name.name());
        if (symbol != null && symbol.isTopLevel() && topLevel.ambiguousValue(name.name())) {
            // Declared twice (reported there): left unresolved, with the error type.
            return;
        }
        if (symbol != null) {
            int order = topLevel.order(symbol);
            // An enum's constants may initialise the variable that declares the enum.
            boolean later = symbol.kind() == Symbol.Kind.ENUM_CONSTANT ? order > initialiserOf : order >= initialiserOf;
            if (initialiserOf >= 0 && symbol.isTopLevel() && later) {
                reporter.report(DiagnosticCode.USED_BEFORE_DECLARATION, name.span(), name.name(), symbol.span().line());
            }
            analysis.names.put(name, symbol);
            return;
        }
        if (functions.containsKey(name.name()) || Builtin.named(name.name()) != null) {
            reporter.report(DiagnosticCode.NOT_A_VALUE, name.span(), name.name());
            return;
        }
        Span later = bodyLocals.get(name.name());
        if (later != null && isAfter(later, name.span())) {
            reporter.report(DiagnosticCode.USED_BEFORE_DECLARATION, name.span(), name.name(), later.line());
            return;
        }
        boolean statement = name == statementName;
        reporter.reportSuggesting(DiagnosticCode.UNDECLARED, name.span(), () -> nearestValue(name.name(), statement),
                name.name());
    }

    private void call(Expr.Call call) {
        FunctionSymbol function = functions.get(call.name());
        if (topLevel.ambiguousFunction(call.name())) {
            // Declared twice (reported there): left unresolved, with the error type.
            return;
        }
        if (function != null) {
            analysis.calls.put(call, function);
            return;
        }
        Builtin builtin = Builtin.named(call.name());
        if (builtin != null) {
            analysis.calls.put(call, builtin);
            return;
        }
        Symbol value = lookup(call.name());
        if (value != null) {
            reporter.report(DiagnosticCode.NOT_A_FUNCTION, call.span(), call.name(), value.kind().description());
        } else {
            reporter.reportSuggesting(DiagnosticCode.UNDECLARED_FUNCTION, call.span(), () -> nearestFunction(call.name()),
                    call.name());
        }
    }

    // ---- did you mean -------------------------------------------------------------------

    /**
     * The value {@code written} may have meant: a local or parameter in scope (innermost
     * first), a top-level name, a flag, {@code true} or {@code false}, then a function (shown
     * with its parentheses) and, for a name that is a whole statement, a keyword.
     */
    private String nearestValue(String written, boolean statement) {
        Map<String, String> shown = new LinkedHashMap<>();
        for (Map<String, Symbol> scope : scopes) {
            scope.keySet().forEach(name -> shown.putIfAbsent(name, name));
        }
        globals.keySet().forEach(name -> shown.putIfAbsent(name, name));
        flags.keySet().forEach(name -> shown.putIfAbsent(name, name));
        shown.putIfAbsent("true", "true");
        shown.putIfAbsent("false", "false");
        if (statement) {
            STATEMENT_KEYWORDS.forEach(keyword -> shown.putIfAbsent(keyword, keyword));
        }
        functions.values().forEach(f -> shown.putIfAbsent(f.name(), f.name() + (f.params().isEmpty() ? "()" : "(...)")));
        for (Builtin builtin : Builtin.values()) {
            shown.putIfAbsent(builtin.starlName(), builtin.starlName() + (builtin.params().isEmpty() ? "()" : "(...)"));
        }
        String nearest = NearestName.among(written, shown.keySet());
        return nearest == null ? null : shown.get(nearest);
    }

    /** The function {@code written} may have meant: one of the program's, then a built-in. */
    private String nearestFunction(String written) {
        List<String> names = new ArrayList<>(functions.keySet());
        for (Builtin builtin : Builtin.values()) {
            names.add(builtin.starlName());
        }
        return NearestName.among(written, names);
    }

    private Symbol lookup(String name) {
        for (Map<String, Symbol> scope : scopes) {
            Symbol symbol = scope.get(name);
            if (symbol != null) {
                return symbol;
            }
        }
        Symbol global = globals.get(name);
        return global != null ? global : flags.get(name);
    }

    private static boolean isAfter(Span a, Span b) {
        return a.line() > b.line() || (a.line() == b.line() && a.column() > b.column());
    }

    /** The first declaration of each local name anywhere in {@code body}, for "used before its declaration". */
    private static Map<String, Span> localsOf(List<Stmt> body) {
        Map<String, Span> found = new HashMap<>();
        collectLocals(body, found);
        return found;
    }

    private static void collectLocals(List<Stmt> body, Map<String, Span> found) {
        for (Stmt stmt : body) {
            if (stmt instanceof Item.VarDecl decl) {
                found.putIfAbsent(decl.name(), decl.span());
            } else {
                for (List<Stmt> inner : stmt.bodies()) {
                    collectLocals(inner, found);
                }
            }
        }
    }
}
