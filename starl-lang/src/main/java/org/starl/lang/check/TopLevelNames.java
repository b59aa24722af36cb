package org.starl.lang.check;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.TypeRef;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * The first pass of the {@link Resolver}: declares the program's top-level names before any
 * use is resolved, so that functions and blocks may use what is declared below them. Values
 * (variables, shared variables, enum constants and the flags), functions and blocks have
 * name spaces of their own. Reports duplicates, names of built-ins taken, and a shared
 * variable's wrong index.
 */
final class TopLevelNames {
    private static final List<String> FLAGS = List.of("active", "done", "failed", "blocked");

    private final Reporter reporter;
    private final Analysis analysis;
    private final TypeResolver types;
    private final Map<String, Symbol> flags = new LinkedHashMap<>();
    private final Map<String, Symbol> globals = new LinkedHashMap<>();
    private final Map<Symbol, Integer> globalOrder = new HashMap<>();
    private final Map<String, FunctionSymbol> functions = new LinkedHashMap<>();
    private final Map<String, Span> blocks = new LinkedHashMap<>();
    /** Top-level value names declared more than once: which declaration a use means is unknown. */
    private final Set<String> ambiguousValues = new HashSet<>();
    /** Function names declared more than once. */
    private final Set<String> ambiguousFunctions = new HashSet<>();

    TopLevelNames(Analysis analysis, Reporter reporter, TypeResolver types) {
        this.analysis = analysis;
        this.reporter = reporter;
        this.types = types;
        for (String flag : FLAGS) {
            flags.put(flag, new Symbol(Symbol.Kind.FLAG, flag, null, Type.Basic.BOOL, false));
        }
    }

    /** The flags by name, in order. */
    Map<String, Symbol> flags() {
        return flags;
    }

    /** The top-level values by name (the first declaration of each), in order. */
    Map<String, Symbol> globals() {
        return globals;
    }

    /** The functions by name (the first declaration of each), in order. */
    Map<String, FunctionSymbol> functions() {
        return functions;
    }

    /** The index of the item that declares top-level value {@code symbol}; -1 for another symbol. */
    int order(Symbol symbol) {
        return globalOrder.getOrDefault(symbol, -1);
    }

    /** True if more than one top-level value is named {@code name}. */
    boolean ambiguousValue(String name) {
        return ambiguousValues.contains(name);
    }

    /** True if more than one function is named {@code name}. */
    boolean ambiguousFunction(String name) {
        return ambiguousFunctions.contains(name);
    }

    /** Declares every top-level name of the program, in order. */
    void declareAll() {
        List<Item> items = analysis.program.items();
        for (int i = 0; i < items.size(); i++) {
            Item item = items.get(i);
            if (item instanceof Item.VarDecl decl) {
                declareGlobal(decl, i);
            } else if (item instanceof Item.SharedDecl decl) {
                declareShared(decl, i);
            } else if (item instanceof Item.FunDecl decl) {
                declareFunction(decl);
            } else if (item instanceof Item.BlockDecl decl) {
                declareBlock(decl);
            }
        }
    }

    private void declareGlobal(Item.VarDecl decl, int order) {
        Type type = types.topLevelType(decl.type(), decl.name());
        if (type instanceof Type.EnumType enumType) {
            declareConstants(enumType, (TypeRef.Enum) decl.type(), order);
        }
        Symbol symbol = new Symbol(Symbol.Kind.GLOBAL, decl.name(), decl.span(), type, isGetId(decl.init()));
        addGlobal(symbol, order);
        analysis.declared.put(decl, symbol);
    }

    private void declareConstants(Type.EnumType type, TypeRef.Enum written, int order) {
        for (TypeRef.Constant constant : written.constants()) {
            addGlobal(new Symbol(Symbol.Kind.ENUM_CONSTANT, constant.name(), constant.span(), type, false), order);
        }
    }

    private void declareShared(Item.SharedDecl decl, int order) {
        if (decl.singleWriter() && !"pid".equals(decl.index())) {
            reporter.report(DiagnosticCode.SW_INDEX_NOT_PID, decl.indexSpan() == null ? decl.span() : decl.indexSpan(),
                    decl.name());
        } else if (!decl.singleWriter() && decl.index() != null) {
            reporter.report(DiagnosticCode.MW_INDEXED, decl.indexSpan(), decl.name());
        }
        Type type = types.sharedType(decl.type());
        if (decl.type() instanceof TypeRef.Enum written) {
            // Refused (a shared enum), but its constants are declared for the uses to find.
            declareConstants((Type.EnumType) types.topLevelType(written, decl.name()), written, order);
        }
        if (!decl.singleWriter() && decl.index() != null) {
            // Indexed as if it had slots: what its uses make of it cannot be checked.
            type = Type.Basic.ERROR;
        }
        Symbol symbol = new Symbol(decl.singleWriter() ? Symbol.Kind.SHARED_SW : Symbol.Kind.SHARED_MW,
                decl.name(), decl.span(), type, false);
        addGlobal(symbol, order);
        analysis.declared.put(decl, symbol);
    }

    private void declareFunction(Item.FunDecl decl) {
        List<Symbol> params = new ArrayList<>();
        Map<String, Span> seen = new HashMap<>();
        for (Item.Param param : decl.params()) {
            Type type = types.localType(param.type(), "a parameter");
            Symbol symbol = new Symbol(Symbol.Kind.PARAM, param.name(), param.span(), type, false);
            Span before = seen.putIfAbsent(param.name(), param.span());
            if (before != null) {
                reporter.report(DiagnosticCode.DUPLICATE, param.span(), param.name(), before.line());
            } else if (flags.containsKey(param.name())) {
                reporter.report(DiagnosticCode.BUILTIN_REDECLARED, param.span(), param.name(), "flag");
            }
            params.add(symbol);
            analysis.declared.put(param, symbol);
        }
        Type result = decl.result() == null ? Type.Basic.VOID : types.localType(decl.result(), "a function result");
        FunctionSymbol function = new FunctionSymbol(decl, params, result);
        analysis.functions.put(decl, function);
        if (Builtin.named(decl.name()) != null) {
            // Refused, yet the program's calls mean this function, not the built-in.
            reporter.report(DiagnosticCode.BUILTIN_REDECLARED, decl.span(), decl.name(), "function");
        }
        FunctionSymbol before = functions.putIfAbsent(decl.name(), function);
        if (before != null) {
            reporter.report(DiagnosticCode.DUPLICATE, decl.span(), decl.name(), before.decl().span().line());
            ambiguousFunctions.add(decl.name());
        }
    }

    private void declareBlock(Item.BlockDecl decl) {
        Span before = blocks.putIfAbsent(decl.name(), decl.span());
        if (before != null) {
            reporter.report(DiagnosticCode.DUPLICATE, decl.span(), decl.name(), before.line());
        }
    }

    private void addGlobal(Symbol symbol, int order) {
        if (flags.containsKey(symbol.name())) {
            // Refused, yet the program's uses of the name mean this declaration, not the flag.
            reporter.report(DiagnosticCode.BUILTIN_REDECLARED, symbol.span(), symbol.name(), "flag");
        }
        Symbol before = globals.putIfAbsent(symbol.name(), symbol);
        if (before != null) {
            reporter.report(DiagnosticCode.DUPLICATE, symbol.span(), symbol.name(), before.span().line());
            ambiguousValues.add(symbol.name());
            return;
        }
        globalOrder.put(symbol, order);
    }

    private static boolean isGetId(Expr init) {
        return init instanceof Expr.Call call && call.name().equals("getId") && call.args().isEmpty();
    }
}
