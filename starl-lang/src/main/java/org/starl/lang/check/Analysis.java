package org.starl.lang.check;

import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.Program;
import org.starl.lang.ast.Stmt;

/**
 * What resolution and checking learnt about a program, for code generation: the symbol of
 * every name, the target of every call, the symbol every declaration introduces, and the
 * type of every expression. Tables are keyed by node identity.
 */
public final class Analysis {
    final Program program;
    final Map<Expr.Name, Symbol> names;
    final Map<Expr.Call, Object> calls;
    final Map<Object, Symbol> declared;
    final Map<Item.FunDecl, FunctionSymbol> functions = new IdentityHashMap<>();
    final Map<Expr, Type> types;
    final Map<Stmt.While, Boolean> constantConditions = new IdentityHashMap<>();
    List<Type.EnumType> enums = List.of();

    /** An analysis of {@code program}, whose source has about {@code sourceChars} characters. */
    Analysis(Program program, int sourceChars) {
        this.program = program;
        // Sized from the source so that the tables of a large program do not grow step by step.
        int nodes = Math.max(64, sourceChars / 8);
        names = new IdentityHashMap<>(nodes / 2);
        calls = new IdentityHashMap<>(nodes / 8);
        declared = new IdentityHashMap<>(nodes / 16);
        types = new IdentityHashMap<>(nodes);
    }

    /** The program analysed. */
    public Program program() {
        return program;
    }

    /** The symbol a name refers to. */
    public Symbol symbol(Expr.Name name) {
        return names.get(name);
    }

    /** What a call calls: a {@link FunctionSymbol} or a {@link Builtin}. */
    public Object callee(Expr.Call call) {
        return calls.get(call);
    }

    /**
     * The symbol introduced by a declaration: a {@link Item.VarDecl} or {@link Item.SharedDecl},
     * a {@link Item.Param}, or the variable of a {@link Stmt.For} or {@link Stmt.Foreach}.
     */
    public Symbol declared(Object declaration) {
        return declared.get(declaration);
    }

    /** The function a declaration declares. */
    public FunctionSymbol function(Item.FunDecl decl) {
        return functions.get(decl);
    }

    /** The type of an expression. */
    public Type type(Expr expr) {
        Type type = types.get(expr);
        return type == null ? Type.Basic.ERROR : type;
    }

    /** The value of a while condition made of literals only, as Java folds it; null if it is not such. */
    public Boolean constantCondition(Stmt.While loop) {
        return constantConditions.get(loop);
    }

    /** The enum types, in declaration order. */
    public List<Type.EnumType> enums() {
        return enums;
    }
}
