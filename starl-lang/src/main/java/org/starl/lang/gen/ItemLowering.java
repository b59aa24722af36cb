package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.function.Supplier;
import org.starl.lang.ast.Item;
import org.starl.lang.check.Analysis;
import org.starl.lang.check.FunctionSymbol;
import org.starl.lang.check.Symbol;
import org.starl.lang.check.Type;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.gen.JavaModel.Call;
import org.starl.lang.gen.JavaModel.Modifiers;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.Named;
import org.starl.lang.gen.JavaModel.Primitive;

/**
 * Lowers the items of a program: each enum a nested Java enum (or a table if it is too
 * large), each top-level variable a field set in the constructor in source order, each
 * shared variable an {@code SwVariable}/{@code MwVariable} field of the runtime's store,
 * each function a method and each block a guard method and an effect method. An effect or
 * a function too large for one method becomes an inner class that runs it in parts.
 */
final class ItemLowering {
    /** An enum with more constants is a table rather than a Java enum, whose class initialiser would be too large. */
    static final int JAVA_ENUM_MAX_CONSTANTS = 1_000;

    private final Analysis analysis;
    private final SourceFile source;
    private final ProgramNames names;
    private final TypeMapping mapping;
    private final ExprLowering exprs;
    private final StmtLowering stmts;
    private final ProgramParts parts;

    ItemLowering(Analysis analysis, SourceFile source, ProgramNames names, TypeMapping mapping, ExprLowering exprs,
                 StmtLowering stmts, ProgramParts parts) {
        this.analysis = analysis;
        this.source = source;
        this.names = names;
        this.mapping = mapping;
        this.exprs = exprs;
        this.stmts = stmts;
        this.parts = parts;
    }

    /** The program's items lowered: the fields and their initialisers, the blocks and the functions, in source order. */
    record LoweredItems(List<JavaModel.Field> fields, List<JavaModel.Stmt> initialisers,
                        List<ProgramParts.BlockCode> blocks, List<JavaModel.Method> functions) {
    }

    /** The nested enum types, naming them and their constants. */
    List<JavaModel.Enum> enums() {
        List<JavaModel.Enum> result = new ArrayList<>();
        for (Type.EnumType type : analysis.enums()) {
            String name = names.types().claim(JavaNames.typeName(type.owner()));
            String shown = type.constants().size() <= 20 ? type.toString()
                    : "enum{" + String.join(", ", type.constants().subList(0, 3)) + ", ... "
                    + type.constants().get(type.constants().size() - 1) + "} (" + type.constants().size() + " values)";
            String comment = "The values of {@code " + type.owner() + "}: " + shown + ".";
            if (type.constants().size() > JAVA_ENUM_MAX_CONSTANTS) {
                mapping.nameEnum(type, name, null);
                result.add(new JavaModel.Enum(comment, name, List.of(), type.constants(),
                        TextLowering.text(String.join(" ", type.constants()))));
                continue;
            }
            JavaNames.Space constants = new JavaNames.Space(Set.of());
            List<String> javaConstants = type.constants().stream().map(constants::claim).toList();
            mapping.nameEnum(type, name, javaConstants);
            result.add(new JavaModel.Enum(comment, name, javaConstants, type.constants(), null));
        }
        return result;
    }

    /** Lowers every item but the enums (which {@link #enums} lowers first), after naming the fields and methods. */
    LoweredItems items() {
        nameMembers();
        LoweredItems lowered = new LoweredItems(new ArrayList<>(), new ArrayList<>(), new ArrayList<>(),
                new ArrayList<>());
        for (Item item : analysis.program().items()) {
            if (item instanceof Item.VarDecl decl) {
                global(decl, lowered.fields(), lowered.initialisers());
            } else if (item instanceof Item.SharedDecl decl) {
                shared(decl, lowered.fields(), lowered.initialisers());
            } else if (item instanceof Item.FunDecl decl) {
                lowered.functions().add(function(decl));
            } else if (item instanceof Item.BlockDecl decl) {
                lowered.blocks().add(block(decl));
            }
        }
        return lowered;
    }

    private void nameMembers() {
        for (Item item : analysis.program().items()) {
            if (item instanceof Item.FunDecl decl) {
                names.nameFunction(analysis.function(decl), JavaNames.user(decl.name()));
            } else if (item instanceof Item.VarDecl || item instanceof Item.SharedDecl) {
                Symbol symbol = analysis.declared(item);
                names.nameField(symbol, parts.variable(JavaNames.user(symbol.name())));
            }
        }
    }

    private void global(Item.VarDecl decl, List<JavaModel.Field> fieldList, List<JavaModel.Stmt> constructor) {
        Symbol symbol = analysis.declared(decl);
        String name = names.field(symbol);
        Type type = symbol.type();
        boolean primitive = type == Basic.INT || type == Basic.FLOAT || type == Basic.BOOL;
        // Every field holds its zero value before the initialisers run, never null.
        JavaModel.Expr zero = primitive && decl.init() != null ? null : mapping.zero(type);
        fieldList.add(new JavaModel.Field(declarationText(decl.span().line()), Modifiers.PRIVATE, mapping.javaType(type), name,
                zero));
        if (decl.init() != null) {
            names.locals().begin();
            JavaModel.Expr value = exprs.storedValue(decl.init(), type);
            constructor.add(new JavaModel.Located(decl.span().line(),
                    new JavaModel.ExprStmt(new JavaModel.Assign(new Name(name), value))));
        }
    }

    private void shared(Item.SharedDecl decl, List<JavaModel.Field> fieldList, List<JavaModel.Stmt> constructor) {
        Symbol symbol = analysis.declared(decl);
        String name = names.field(symbol);
        Type type = symbol.type();
        String holder = decl.singleWriter() ? mapping.use("SwVariable", "org.starl.runtime.dsm.SwVariable")
                : mapping.use("MwVariable", "org.starl.runtime.dsm.MwVariable");
        if (type instanceof Type.ListOf) {
            mapping.require("java.util.List");
        }
        fieldList.add(new JavaModel.Field(declarationText(decl.span().line()), Modifiers.PRIVATE_FINAL,
                new Named(holder, mapping.boxedType(type)), name, null));
        names.locals().begin();
        JavaModel.Expr initial = decl.init() == null ? mapping.sharedZero(type) : exprs.boxedValue(decl.init(), type);
        JavaModel.Expr declare = new Call(new Call(new Name("ctx"), "shared", List.of()),
                decl.singleWriter() ? "singleWriter" : "multiWriter",
                List.of(new JavaModel.StringLit(decl.name()), mapping.valueType(type), initial));
        constructor.add(new JavaModel.Located(decl.span().line(),
                new JavaModel.ExprStmt(new JavaModel.Assign(new Name(name), declare))));
    }

    /** A declaration's source line, as its field's comment. */
    private String declarationText(int line) {
        String text = source.line(line).strip();
        if (text.length() > 200) {
            text = text.substring(0, 200) + " ...";
        }
        return text;
    }

    private JavaModel.Method function(Item.FunDecl decl) {
        FunctionSymbol symbol = analysis.function(decl);
        stmts.within(symbol);
        LocalNames locals = names.locals();
        locals.begin();
        List<JavaModel.Param> params = new ArrayList<>();
        for (Symbol param : symbol.params()) {
            params.add(new JavaModel.Param(mapping.javaType(param.type()), locals.declare(param)));
        }
        List<JavaModel.Stmt> body = stmts.body(decl.body());
        JavaModel.TypeRef result = mapping.javaType(symbol.result());
        if (CodeSize.of(body) > CodeSize.METHOD_BUDGET) {
            body = inParts(JavaNames.typeName(decl.name()) + "Function", "function " + decl.name(), params, result,
                    () -> {
                        locals.begin(true);
                        symbol.params().forEach(locals::declare);
                        return stmts.body(decl.body());
                    });
        }
        stmts.within(null);
        return new JavaModel.Method(Lowering.fileName(source) + ":" + decl.span().line() + ": fun " + decl.name(), false,
                Modifiers.PRIVATE, result, names.function(symbol), params, body);
    }

    private ProgramParts.BlockCode block(Item.BlockDecl decl) {
        String guard = names.methods().claim(decl.name() + "Guard");
        String effect = names.methods().claim(decl.name() + "Effect");
        String where = Lowering.fileName(source) + ":" + decl.span().line() + ": " + (decl.atomic() ? "atomic " : "")
                + decl.name() + "()";
        List<JavaModel.Method> out = new ArrayList<>();
        LocalNames locals = names.locals();
        locals.begin();
        out.add(new JavaModel.Method(where + " pre", false, Modifiers.PRIVATE, Primitive.BOOLEAN, guard, List.of(),
                List.of(new JavaModel.Located(decl.guard().span().line(), new JavaModel.Return(exprs.expr(decl.guard()))))));
        locals.begin();
        List<JavaModel.Stmt> effectBody = stmts.body(decl.effect());
        if (CodeSize.of(effectBody) > CodeSize.METHOD_BUDGET) {
            effectBody = inParts(JavaNames.typeName(decl.name()) + "Effect", "the effect of " + decl.name() + "()",
                    List.of(), Primitive.VOID, () -> {
                        locals.begin(true);
                        return stmts.body(decl.effect());
                    });
        }
        out.add(new JavaModel.Method(where + " eff", false, Modifiers.PRIVATE, Primitive.VOID, effect, List.of(),
                effectBody));
        // Its name, its listing and its cases in a dispatch cost some 25 units besides its methods.
        int size = 25;
        for (JavaModel.Method method : out) {
            size += 4 + CodeSize.of(method.body());
        }
        return new ProgramParts.BlockCode(decl.name(), decl.atomic(), guard, effect, out, size);
    }

    /**
     * A body too large for one method (an effect's or a function's), as an inner class of its
     * own that runs it in parts; returns the body that calls it. What the parts share are the
     * class's fields: the parameters and every local, each under a name of its own (a new
     * instance each call, so they start afresh as locals do, and a recursive call has its
     * own). The top-level statements are packed into {@code part1()}, {@code part2()} ...;
     * a nested body too large for its method becomes methods of its own ({@link BodyParts}).
     * A {@code return} stores its value in {@code result}, sets {@code returned} and leaves
     * its method; the methods after it then do not run.
     *
     * @param lower lowers the body (after {@code locals.begin(true)}: names all distinct)
     */
    private List<JavaModel.Stmt> inParts(String base, String what, List<JavaModel.Param> params,
                                         JavaModel.TypeRef resultType,
                                         Supplier<List<JavaModel.Stmt>> lower) {
        List<JavaModel.Stmt> body = lower.get();
        Set<String> programFields = names.fieldNames();
        if (hoisted().stream().anyMatch(local -> programFields.contains(local.name()))) {
            // A local named like a variable of the program: as a field it would hide the
            // variable in the whole class, so the program's fields are qualified.
            names.qualifyFields(true);
            body = lower.get();
            names.qualifyFields(false);
        }
        List<JavaModel.Field> frame = new ArrayList<>();
        frame.add(parts.context(Modifiers.FINAL));
        frame.addAll(hoisted());
        boolean value = resultType != Primitive.VOID;
        boolean returns = value || body.stream().anyMatch(BodyParts::returns);
        if (value) {
            frame.add(new JavaModel.Field("The value returned.", Modifiers.NONE, resultType, "result", null));
        }
        if (returns) {
            frame.add(new JavaModel.Field("Set by a return: the parts after it do not run.", Modifiers.NONE,
                    Primitive.BOOLEAN, "returned", null));
            body = BodyParts.storingReturns(body);
        }
        return parts.frame(base, what, frame, params, resultType, returns, body);
    }

    /** The locals and parameters just lowered (with distinct names), as fields of a frame. */
    private List<JavaModel.Field> hoisted() {
        List<JavaModel.Field> fields = new ArrayList<>();
        LocalNames locals = names.locals();
        for (Symbol symbol : locals.declared()) {
            fields.add(new JavaModel.Field(null, Modifiers.NONE, mapping.javaType(symbol.type()), locals.nameOf(symbol),
                    null));
        }
        return fields;
    }
}
