package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.Supplier;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.Stmt;
import org.starl.lang.check.Analysis;
import org.starl.lang.check.Builtin;
import org.starl.lang.check.FunctionSymbol;
import org.starl.lang.check.Symbol;
import org.starl.lang.check.Type;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.gen.JavaModel.Atom;
import org.starl.lang.gen.JavaModel.Call;

/**
 * Decides what Java a checked program becomes (the {@link JavaModel}); spelling it is the
 * emitter's job. The mapping:
 * <ul>
 *   <li>Int, Float, Bool are {@code long}, {@code double}, {@code boolean}; a list is an
 *       {@code ArrayList} of the boxed type; an enum is a nested Java enum;</li>
 *   <li>top-level variables are fields set in the constructor in source order; shared
 *       variables are {@code SwVariable}/{@code MwVariable} fields of the runtime's store;</li>
 *   <li>each block is a guard method and an effect method; each function a method;</li>
 *   <li>lists and positions are values: a list read from a variable is copied when it is
 *       stored, and {@code p.x = e} becomes {@code p = p.withX(e)};</li>
 *   <li>indexing, Int division and remainder go through the runtime's {@code Builtins}, so
 *       that their errors are StarL run-time errors;</li>
 *   <li>names are as {@link JavaNames} says, so no StarL name clashes with a Java one;</li>
 *   <li>what would pass a limit of the class-file format is split, as {@link CodeSize}
 *       estimates it: blocks, initialisers and long effects go to inner classes and
 *       methods, a large enum is a table, long string literals are text constants.</li>
 * </ul>
 */
final class Lowering {
    private static final String BUILTINS = "org.starl.runtime.program.Builtins.*";
    /** An enum with more constants is a table rather than a Java enum, whose class initialiser would be too large. */
    static final int JAVA_ENUM_MAX_CONSTANTS = 1_000;
    /** A string literal longer than this is a text constant built when the class is initialised. */
    static final int INLINE_LITERAL_CHARS = 1_000;
    /**
     * The most characters of constants one string concatenation may fold together: javac
     * joins them into one constant, whose modified UTF-8 (up to three bytes a character) may
     * not exceed 65,535 bytes.
     */
    static final int CONCATENATED_CONSTANT_CHARS = 10_000;
    /** The length of each literal piece of a text constant. */
    static final int TEXT_PIECE_CHARS = 8_000;

    private final Analysis analysis;
    private final Reporter reporter;
    private final SourceFile source;
    private final String packageName;
    private final TypeMapping mapping = new TypeMapping();
    private final Set<JavaModel.Expr> boxed = Collections.newSetFromMap(new IdentityHashMap<>());
    /** Characters of constants in a string concatenation, by its lowered expression. */
    private final Map<JavaModel.Expr, Integer> constantChars = new IdentityHashMap<>();
    private boolean usesBuiltins;
    /** Set when the program calls a coordination built-in: its class then asks for the coordination services. */
    private boolean usesCoordination;

    private final String className;
    /** Names of the nested types: enums and the classes a large program is split into. */
    private final JavaNames.Space types;
    /** Names of the generated methods: guards, effects. */
    private final JavaNames.Space methods;
    private final Map<Symbol, String> fieldNames = new IdentityHashMap<>();
    private final Map<FunctionSymbol, String> methodNames = new IdentityHashMap<>();
    private final LocalNames locals = new LocalNames();
    /** Long string literals: their text constants (static fields) by value. */
    private final Map<String, String> texts = new java.util.LinkedHashMap<>();
    private final List<JavaModel.Field> textFields = new ArrayList<>();
    private final ProgramParts parts;

    private FunctionSymbol function;
    /** True while an effect whose locals are fields of its own class is lowered: fields of the program are then qualified. */
    private boolean qualifyFields;

    Lowering(Analysis analysis, Reporter reporter, String packageName) {
        this.analysis = analysis;
        this.reporter = reporter;
        this.source = reporter.source();
        this.packageName = packageName;
        this.className = JavaNames.className(source.programName());
        Set<String> reservedTypes = new HashSet<>(JavaNames.TYPES);
        reservedTypes.add(className);
        this.types = new JavaNames.Space(reservedTypes);
        Set<String> reservedMethods = new HashSet<>(JavaNames.METHODS);
        reservedMethods.addAll(List.of("addTo", "run", "getAsBoolean"));
        this.methods = new JavaNames.Space(reservedMethods);
        this.parts = new ProgramParts(className, types, mapping);
    }

    String className() {
        return className;
    }

    JavaModel.Unit lower() {
        List<JavaModel.Enum> enums = enums();
        nameMembers();
        List<JavaModel.Field> fieldList = new ArrayList<>();
        List<JavaModel.Stmt> initialisers = new ArrayList<>();
        List<ProgramParts.BlockCode> blocks = new ArrayList<>();
        List<JavaModel.Method> functionMethods = new ArrayList<>();
        for (Item item : analysis.program().items()) {
            if (item instanceof Item.VarDecl decl) {
                global(decl, fieldList, initialisers);
            } else if (item instanceof Item.SharedDecl decl) {
                shared(decl, fieldList, initialisers);
            } else if (item instanceof Item.FunDecl decl) {
                functionMethods.add(function(decl));
            } else if (item instanceof Item.BlockDecl decl) {
                blocks.add(block(decl));
            }
        }
        mapping.require("java.util.List");
        // Not List.of: compiled programs run on Android API level 26 too, which lacks it.
        mapping.require("org.starl.runtime.util.Lists");
        mapping.require("org.starl.runtime.program.AppContext");
        mapping.require("org.starl.runtime.program.Block");
        mapping.require("org.starl.runtime.program.StarlProgram");

        int fieldsSize = 0;
        for (JavaModel.Field field : fieldList) {
            fieldsSize += 2 + (field.init() == null ? 0 : CodeSize.of(field.init()));
        }
        int blocksSize = 0;
        for (ProgramParts.BlockCode block : blocks) {
            blocksSize += block.size();
        }
        int initialiserSize = fieldsSize + CodeSize.of(initialisers);
        int functionsSize = 0;
        for (JavaModel.Method method : functionMethods) {
            functionsSize += 4 + CodeSize.of(method.body());
        }
        // A large program is split: its blocks, its initialisers or both go to inner classes,
        // each with a constant pool of its own, in methods each well under the bytecode limit.
        boolean splitBlocks = blocks.size() > ProgramParts.BLOCKS_LISTED_BY_REFERENCE
                || blocksSize + initialiserSize + functionsSize > CodeSize.CLASS_BUDGET;
        boolean splitInitialisers = initialiserSize > CodeSize.METHOD_BUDGET
                || initialiserSize + functionsSize + (splitBlocks ? 0 : blocksSize) > CodeSize.CLASS_BUDGET;

        List<JavaModel.Stmt> constructor = new ArrayList<>();
        constructor.add(new JavaModel.ExprStmt(new Call(null, "super", List.of(new Atom("ctx")))));
        List<JavaModel.Method> methodList = new ArrayList<>();
        methodList.add(new JavaModel.Method(null, true, "public", "String", "name", List.of(),
                List.of(new JavaModel.Return(new Atom(javaString(source.programName()))))));
        if (!splitInitialisers) {
            constructor.addAll(initialisers);
        } else {
            List<JavaModel.Field> split = new ArrayList<>();
            List<JavaModel.Stmt> all = new ArrayList<>();
            for (JavaModel.Field field : fieldList) {
                // Java's default values are StarL's zeroes for Int, Float and Bool; the others are set first.
                boolean primitive = field.type().equals("long") || field.type().equals("double")
                        || field.type().equals("boolean");
                if (field.init() != null && !primitive) {
                    all.add(new JavaModel.ExprStmt(new JavaModel.Assign(new Atom(field.name()), "=", field.init())));
                }
                split.add(new JavaModel.Field(field.comment(), "private", field.type(), field.name(), null));
            }
            fieldList = split;
            all.addAll(initialisers);
            constructor.addAll(parts.partClasses("Initialiser", "the initialisers of the variables, in source order", all));
        }
        List<JavaModel.Method> blockMethods = new ArrayList<>();
        List<JavaModel.Stmt> blocksBody = new ArrayList<>();
        if (!splitBlocks) {
            List<JavaModel.Expr> registrations = new ArrayList<>();
            for (ProgramParts.BlockCode block : blocks) {
                registrations.add(block.registration(new JavaModel.MethodRef("this", block.guard()),
                        new JavaModel.MethodRef("this", block.effect())));
                blockMethods.addAll(block.methods());
            }
            blocksBody.add(new JavaModel.Return(new Call(new Atom("Lists"), "of", registrations, !registrations.isEmpty())));
        } else {
            mapping.require("java.util.ArrayList");
            blocksBody.add(new JavaModel.Local("List<Block>", "blocks", new JavaModel.New("ArrayList<>", List.of())));
            parts.blockGroups(blocks, blocksBody);
            blocksBody.add(new JavaModel.Return(new Call(new Atom("Lists"), "copyOf", List.of(new Atom("blocks")))));
        }
        methodList.add(new JavaModel.Method(null, true, "public", "List<Block>", "blocks", List.of(), blocksBody));
        if (usesCoordination) {
            methodList.add(new JavaModel.Method(null, true, "public", "boolean", "usesCoordination", List.of(),
                    List.of(new JavaModel.Return(new Atom("true")))));
        }
        methodList.addAll(blockMethods);
        methodList.addAll(functionMethods);
        List<JavaModel.Field> allFields = new ArrayList<>(textFields);
        allFields.addAll(parts.spreadFields(fieldList));
        JavaModel.Class type = new JavaModel.Class(
                List.of("The StarL program {@code " + source.programName() + "}, compiled from {@code "
                        + escapeJavadoc(fileName()) + "}."),
                className, "StarlProgram", enums, allFields,
                new JavaModel.Constructor("public", className, List.of(new JavaModel.Param("AppContext", "ctx")),
                        constructor),
                methodList, parts.nested());
        return new JavaModel.Unit(packageName, mapping.imports(),
                usesBuiltins ? List.of(BUILTINS) : List.of(), type);
    }

    private String fileName() {
        String name = source.name().replace('\\', '/');
        return name.substring(name.lastIndexOf('/') + 1);
    }

    // ---- names --------------------------------------------------------------------------

    private List<JavaModel.Enum> enums() {
        List<JavaModel.Enum> result = new ArrayList<>();
        for (Type.EnumType type : analysis.enums()) {
            String name = types.claim(JavaNames.typeName(type.owner()));
            String shown = type.constants().size() <= 20 ? type.toString()
                    : "enum{" + String.join(", ", type.constants().subList(0, 3)) + ", ... "
                    + type.constants().get(type.constants().size() - 1) + "} (" + type.constants().size() + " values)";
            String comment = "The values of {@code " + type.owner() + "}: " + shown + ".";
            if (type.constants().size() > JAVA_ENUM_MAX_CONSTANTS) {
                mapping.nameEnum(type, name, null);
                result.add(new JavaModel.Enum(comment, name, List.of(), type.constants(),
                        text(String.join(" ", type.constants()))));
                continue;
            }
            JavaNames.Space constants = new JavaNames.Space(Set.of());
            List<String> javaConstants = type.constants().stream().map(constants::claim).toList();
            mapping.nameEnum(type, name, javaConstants);
            result.add(new JavaModel.Enum(comment, name, javaConstants, type.constants(), null));
        }
        return result;
    }

    private void nameMembers() {
        for (Item item : analysis.program().items()) {
            if (item instanceof Item.FunDecl decl) {
                methodNames.put(analysis.function(decl), JavaNames.user(decl.name()));
            } else if (item instanceof Item.VarDecl || item instanceof Item.SharedDecl) {
                Symbol symbol = analysis.declared(item);
                fieldNames.put(symbol, parts.variable(JavaNames.user(symbol.name())));
            }
        }
    }

    // ---- top level ----------------------------------------------------------------------

    private void global(Item.VarDecl decl, List<JavaModel.Field> fieldList, List<JavaModel.Stmt> constructor) {
        Symbol symbol = analysis.declared(decl);
        String name = fieldNames.get(symbol);
        Type type = symbol.type();
        boolean primitive = type == Basic.INT || type == Basic.FLOAT || type == Basic.BOOL;
        // Every field holds its zero value before the initialisers run, never null.
        JavaModel.Expr zero = primitive && decl.init() != null ? null : mapping.zero(type);
        fieldList.add(new JavaModel.Field(declarationText(decl.span().line()), "private", mapping.javaType(type), name, zero));
        if (decl.init() != null) {
            locals.begin();
            JavaModel.Expr value = storedValue(decl.init(), type);
            constructor.add(new JavaModel.Located(decl.span().line(),
                    new JavaModel.ExprStmt(new JavaModel.Assign(new Atom(name), "=", value))));
        }
    }

    private void shared(Item.SharedDecl decl, List<JavaModel.Field> fieldList, List<JavaModel.Stmt> constructor) {
        Symbol symbol = analysis.declared(decl);
        String name = fieldNames.get(symbol);
        Type type = symbol.type();
        String holder = decl.singleWriter() ? mapping.use("SwVariable", "org.starl.runtime.dsm.SwVariable")
                : mapping.use("MwVariable", "org.starl.runtime.dsm.MwVariable");
        if (type instanceof Type.ListOf) {
            mapping.require("java.util.List");
        }
        fieldList.add(new JavaModel.Field(declarationText(decl.span().line()), "private final",
                holder + "<" + mapping.boxedType(type) + ">", name, null));
        locals.begin();
        JavaModel.Expr initial = decl.init() == null ? mapping.sharedZero(type) : boxedValue(decl.init(), type);
        JavaModel.Expr declare = new Call(new Call(new Atom("ctx"), "shared", List.of()),
                decl.singleWriter() ? "singleWriter" : "multiWriter",
                List.of(new Atom(javaString(decl.name())), mapping.valueType(type), initial));
        constructor.add(new JavaModel.Located(decl.span().line(),
                new JavaModel.ExprStmt(new JavaModel.Assign(new Atom(name), "=", declare))));
    }

    private String declarationText(int line) {
        String text = source.line(line).strip();
        if (text.length() > 200) {
            text = text.substring(0, 200) + " ...";
        }
        return escapeJavadoc(text);
    }

    private JavaModel.Method function(Item.FunDecl decl) {
        FunctionSymbol symbol = analysis.function(decl);
        function = symbol;
        locals.begin();
        List<JavaModel.Param> params = new ArrayList<>();
        for (Symbol param : symbol.params()) {
            params.add(new JavaModel.Param(mapping.javaType(param.type()), locals.declare(param)));
        }
        List<JavaModel.Stmt> body = body(decl.body());
        String result = mapping.javaType(symbol.result());
        if (CodeSize.of(body) > CodeSize.METHOD_BUDGET) {
            body = inParts(JavaNames.typeName(decl.name()) + "Function", "function " + decl.name(), params, result,
                    () -> {
                        locals.begin(true);
                        symbol.params().forEach(locals::declare);
                        return body(decl.body());
                    });
        }
        function = null;
        return new JavaModel.Method(escapeJavadoc(fileName()) + ":" + decl.span().line() + ": fun " + decl.name(), false,
                "private", result, methodNames.get(symbol), params, body);
    }

    private ProgramParts.BlockCode block(Item.BlockDecl decl) {
        String guard = methods.claim(decl.name() + "Guard");
        String effect = methods.claim(decl.name() + "Effect");
        String where = escapeJavadoc(fileName()) + ":" + decl.span().line() + ": " + (decl.atomic() ? "atomic " : "")
                + decl.name() + "()";
        List<JavaModel.Method> out = new ArrayList<>();
        locals.begin();
        out.add(new JavaModel.Method(where + " pre", false, "private", "boolean", guard, List.of(),
                List.of(new JavaModel.Located(decl.guard().span().line(), new JavaModel.Return(expr(decl.guard()))))));
        locals.begin();
        List<JavaModel.Stmt> effectBody = body(decl.effect());
        if (CodeSize.of(effectBody) > CodeSize.METHOD_BUDGET) {
            effectBody = inParts(JavaNames.typeName(decl.name()) + "Effect", "the effect of " + decl.name() + "()",
                    List.of(), "void", () -> {
                        locals.begin(true);
                        return body(decl.effect());
                    });
        }
        out.add(new JavaModel.Method(where + " eff", false, "private", "void", effect, List.of(), effectBody));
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
    private List<JavaModel.Stmt> inParts(String base, String what, List<JavaModel.Param> params, String resultType,
                                         Supplier<List<JavaModel.Stmt>> lower) {
        List<JavaModel.Stmt> body = lower.get();
        Set<String> programFields = new HashSet<>(fieldNames.values());
        if (hoisted().stream().anyMatch(local -> programFields.contains(local.name()))) {
            // A local named like a variable of the program: as a field it would hide the
            // variable in the whole class, so the program's fields are qualified.
            qualifyFields = true;
            body = lower.get();
            qualifyFields = false;
        }
        List<JavaModel.Field> frame = new ArrayList<>();
        frame.add(parts.context("final"));
        frame.addAll(hoisted());
        boolean value = !resultType.equals("void");
        boolean returns = value || body.stream().anyMatch(BodyParts::returns);
        if (value) {
            frame.add(new JavaModel.Field("The value returned.", "", resultType, "result", null));
        }
        if (returns) {
            frame.add(new JavaModel.Field("Set by a return: the parts after it do not run.", "", "boolean", "returned",
                    null));
            body = BodyParts.storingReturns(body);
        }
        return parts.frame(base, what, frame, params, resultType, returns, body);
    }

    /** The locals and parameters just lowered (with distinct names), as fields of a frame. */
    private List<JavaModel.Field> hoisted() {
        List<JavaModel.Field> fields = new ArrayList<>();
        for (Symbol symbol : locals.declared()) {
            fields.add(new JavaModel.Field(null, "", mapping.javaType(symbol.type()), locals.nameOf(symbol), null));
        }
        return fields;
    }

    // ---- statements ---------------------------------------------------------------------

    private List<JavaModel.Stmt> body(List<Stmt> stmts) {
        List<JavaModel.Stmt> out = new ArrayList<>();
        locals.push();
        for (Stmt stmt : stmts) {
            stmt(stmt, out);
        }
        locals.pop();
        return out;
    }

    /** Lowers one statement into {@code out}, each Java statement it becomes located at its StarL line. */
    private void stmt(Stmt stmt, List<JavaModel.Stmt> out) {
        int from = out.size();
        lowered(stmt, out);
        int line = lineOf(stmt);
        for (int i = from; i < out.size(); i++) {
            out.set(i, new JavaModel.Located(line, out.get(i)));
        }
    }

    /** The line a run-time error in {@code stmt} is reported at: an assignment's is its target's, not its operator's. */
    private static int lineOf(Stmt stmt) {
        if (stmt instanceof Stmt.Assign assign) {
            return assign.target().span().line();
        }
        if (stmt instanceof Stmt.Step step) {
            return step.target().span().line();
        }
        return stmt.span().line();
    }

    private void lowered(Stmt stmt, List<JavaModel.Stmt> out) {
        if (stmt instanceof Item.VarDecl decl) {
            Symbol symbol = analysis.declared(decl);
            String name = locals.declare(symbol);
            JavaModel.Expr init = decl.init() == null ? mapping.zero(symbol.type()) : storedValue(decl.init(), symbol.type());
            out.add(new JavaModel.Local(mapping.javaType(symbol.type()), name, init));
        } else if (stmt instanceof Stmt.Assign assign) {
            assign(assign, out);
        } else if (stmt instanceof Stmt.Step step) {
            step(step, out);
        } else if (stmt instanceof Stmt.If branches) {
            out.add(ifChain(branches, 0));
        } else if (stmt instanceof Stmt.For loop) {
            JavaModel.Expr from = expr(loop.from());
            JavaModel.Expr to = expr(loop.to());
            locals.push();
            String var = locals.declare(analysis.declared(loop));
            // The upper bound is evaluated once, before the first iteration.
            String end = locals.claim(var + "End");
            List<JavaModel.Stmt> body = body(loop.body());
            locals.pop();
            out.add(new JavaModel.CountedFor(var, from, end, to, body));
        } else if (stmt instanceof Stmt.Foreach loop) {
            foreach(loop, out);
        } else if (stmt instanceof Stmt.While loop) {
            Boolean constant = analysis.constantCondition(loop);
            if (Boolean.FALSE.equals(constant)) {
                // Java rejects a loop that can never run; it is left out.
                out.add(new JavaModel.Comment("while " + "loop of line " + loop.span().line() + " never runs"));
                return;
            }
            JavaModel.Expr condition = Boolean.TRUE.equals(constant) ? new Atom("true") : expr(loop.condition());
            out.add(new JavaModel.While(condition, body(loop.body())));
        } else if (stmt instanceof Stmt.Return ret) {
            out.add(new JavaModel.Return(ret.value() == null ? null : storedValue(ret.value(), function.result())));
        } else if (stmt instanceof Stmt.ExprStmt exprStmt) {
            if (exprStmt.expr() instanceof Expr.MethodCall call && !call.method().equals("size")) {
                listMutation(call, out);
            } else {
                out.add(new JavaModel.ExprStmt(expr(exprStmt.expr())));
            }
        }
    }

    private JavaModel.If ifChain(Stmt.If branches, int from) {
        Stmt.Branch branch = branches.branches().get(from);
        JavaModel.Expr condition = expr(branch.condition());
        List<JavaModel.Stmt> then = body(branch.body());
        List<JavaModel.Stmt> otherwise = null;
        if (from + 1 < branches.branches().size()) {
            // An elseif is located at its own line.
            otherwise = List.of(new JavaModel.Located(branches.branches().get(from + 1).condition().span().line(),
                    ifChain(branches, from + 1)));
        } else if (branches.otherwise() != null) {
            otherwise = body(branches.otherwise());
        }
        return new JavaModel.If(condition, then, otherwise);
    }

    private void foreach(Stmt.Foreach loop, List<JavaModel.Stmt> out) {
        JavaModel.Expr list = expr(loop.list());
        // Iterate over a copy if the body changes the list it walks.
        if (loop.list() instanceof Expr.Name name && mutates(loop.body(), analysis.symbol(name))) {
            list = new JavaModel.New("ArrayList<>", List.of(list));
            mapping.require("java.util.ArrayList");
        }
        locals.push();
        Symbol var = analysis.declared(loop);
        if (var.type() instanceof Type.ListOf) {
            // The slots of a sharedsw list variable are shared lists; the loop variable is a local copy.
            String each = locals.claim("each");
            String name = locals.declare(var);
            List<JavaModel.Stmt> body = new ArrayList<>();
            body.add(new JavaModel.Local(mapping.javaType(var.type()), name,
                    new JavaModel.New("ArrayList<>", List.of(new Atom(each)))));
            body.addAll(body(loop.body()));
            locals.pop();
            out.add(new JavaModel.Foreach(mapping.boxedType(var.type()), each, list, body));
            return;
        }
        String name = locals.declare(var);
        List<JavaModel.Stmt> body = body(loop.body());
        locals.pop();
        out.add(new JavaModel.Foreach(mapping.javaType(var.type()), name, list, body));
    }

    private boolean mutates(List<Stmt> body, Symbol list) {
        for (Stmt stmt : body) {
            if (stmt instanceof Stmt.ExprStmt e && e.expr() instanceof Expr.MethodCall call
                    && call.target() instanceof Expr.Name target && analysis.symbol(target) == list) {
                return true;
            }
            if (stmt instanceof Stmt.ExprStmt e && e.expr() instanceof Expr.Call call
                    && analysis.callee(call) instanceof FunctionSymbol) {
                return true;
            }
            if (stmt instanceof Stmt.Assign assign && assign.target() instanceof Expr.Name target
                    && analysis.symbol(target) == list) {
                return true;
            }
            for (List<Stmt> inner : innerBodies(stmt)) {
                if (mutates(inner, list)) {
                    return true;
                }
            }
        }
        return false;
    }

    private static List<List<Stmt>> innerBodies(Stmt stmt) {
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

    // ---- places: reads and writes -------------------------------------------------------

    /** A place that can be written, with its indexes already lowered (once). */
    private sealed interface Place {
    }

    /** A variable: local, parameter, field or sharedmw. */
    private record VarPlace(Symbol symbol) implements Place {
    }

    /** This robot's slot of a sharedsw variable. */
    private record SlotPlace(Symbol symbol, JavaModel.Expr index) implements Place {
    }

    /** An element of a list. */
    private record ElementPlace(Place list, JavaModel.Expr index, String description, Type element) implements Place {
    }

    /** A field of a position. */
    private record FieldPlace(Place position, String field) implements Place {
    }

    /** Lowers a place; indexes with calls in them go to temporaries in {@code pre}. */
    private Place place(Expr target, List<JavaModel.Stmt> pre) {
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
        return new ElementPlace(place(index.target(), pre), position, describe(index.target()), analysis.type(index));
    }

    /** An index evaluated once: as it is if it has no calls, else through a temporary. */
    private JavaModel.Expr once(Expr index, List<JavaModel.Stmt> pre) {
        JavaModel.Expr lowered = expr(index);
        if (pure(index)) {
            return lowered;
        }
        String temp = locals.claim("index");
        pre.add(new JavaModel.Local("long", temp, lowered));
        return new Atom(temp);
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

    private JavaModel.Expr read(Place place) {
        if (place instanceof VarPlace var) {
            return variable(var.symbol());
        }
        if (place instanceof SlotPlace slot) {
            return boxedResult(new Call(field(slot.symbol()), "get", List.of(slot.index())));
        }
        if (place instanceof ElementPlace element) {
            return boxedResult(builtin("at", read(element.list()), element.index(), new Atom(javaString(element.description()))));
        }
        FieldPlace field = (FieldPlace) place;
        return new Call(read(field.position()), field.field(), List.of());
    }

    /** True if writing into {@code place} must copy and write back the whole shared value. */
    private static boolean shared(Place place) {
        if (place instanceof VarPlace var) {
            return var.symbol().kind() == Symbol.Kind.SHARED_MW;
        }
        return place instanceof SlotPlace;
    }

    /** Writes {@code value} (already of the place's Java type, boxed if need be) into {@code place}. */
    private void write(Place place, JavaModel.Expr value, List<JavaModel.Stmt> out) {
        if (place instanceof VarPlace var) {
            if (var.symbol().kind() == Symbol.Kind.SHARED_MW) {
                out.add(new JavaModel.ExprStmt(new Call(field(var.symbol()), "set", List.of(value))));
            } else {
                out.add(new JavaModel.ExprStmt(new JavaModel.Assign(variable(var.symbol()), "=", value)));
            }
        } else if (place instanceof SlotPlace slot) {
            out.add(new JavaModel.ExprStmt(new Call(field(slot.symbol()), "set", List.of(slot.index(), value))));
        } else if (place instanceof ElementPlace element) {
            JavaModel.Expr description = new Atom(javaString(element.description()));
            if (!shared(element.list())) {
                out.add(new JavaModel.ExprStmt(builtin("setAt", read(element.list()), element.index(), value, description)));
                return;
            }
            // A shared list is immutable: change a copy and write the copy back.
            Type listType = new Type.ListOf(element.element());
            String copy = locals.claim("copy");
            List<JavaModel.Stmt> block = new ArrayList<>();
            block.add(new JavaModel.Local(mapping.javaType(listType), copy, new JavaModel.New("ArrayList<>",
                    List.of(read(element.list())))));
            block.add(new JavaModel.ExprStmt(builtin("setAt", new Atom(copy), element.index(), value, description)));
            write(element.list(), new Atom(copy), block);
            out.add(new JavaModel.Block(block));
        } else {
            FieldPlace field = (FieldPlace) place;
            String with = "with" + JavaNames.capitalised(field.field());
            write(field.position(), new Call(read(field.position()), with, List.of(unboxed(value, Basic.FLOAT))), out);
        }
    }

    private void assign(Stmt.Assign assign, List<JavaModel.Stmt> out) {
        List<JavaModel.Stmt> pre = new ArrayList<>();
        locals.push();
        Place place = place(assign.target(), pre);
        Type targetType = analysis.type(assign.target());
        Type valueType = analysis.type(assign.value());
        List<JavaModel.Stmt> stmts = new ArrayList<>(pre);
        if (assign.op() == Stmt.AssignOp.ASSIGN) {
            write(place, sinkValue(place, assign.value(), targetType), stmts);
        } else if (place instanceof VarPlace var && !shared(place) && !isIntDivision(assign, targetType, valueType)) {
            JavaModel.Expr value = operand(assign.value(), targetType);
            if (targetType == Basic.STRING) {
                value = text(value, valueType);
            }
            stmts.add(new JavaModel.ExprStmt(new JavaModel.Assign(variable(var.symbol()), assign.op().symbol(), value)));
        } else {
            JavaModel.Expr combined = binary(assign.op().binary(), read(place), targetType,
                    operand(assign.value(), targetType), valueType);
            write(place, sink(place, combined, resultType(assign.op().binary(), targetType, valueType), targetType), stmts);
        }
        locals.pop();
        emit(stmts, pre, out);
    }

    private static boolean isIntDivision(Stmt.Assign assign, Type target, Type value) {
        return assign.op() == Stmt.AssignOp.DIVIDE && target == Basic.INT && value == Basic.INT;
    }

    private static Type resultType(Expr.BinaryOp op, Type left, Type right) {
        if (left == Basic.STRING || right == Basic.STRING) {
            return Basic.STRING;
        }
        return left == Basic.INT && right == Basic.INT ? Basic.INT : Basic.FLOAT;
    }

    private void step(Stmt.Step step, List<JavaModel.Stmt> out) {
        List<JavaModel.Stmt> pre = new ArrayList<>();
        locals.push();
        Place place = place(step.target(), pre);
        Type type = analysis.type(step.target());
        List<JavaModel.Stmt> stmts = new ArrayList<>(pre);
        if (place instanceof VarPlace var && !shared(place)) {
            stmts.add(new JavaModel.ExprStmt(new JavaModel.Postfix(variable(var.symbol()), step.increment() ? "++" : "--")));
        } else {
            JavaModel.Expr one = new Atom(type == Basic.INT ? "1L" : "1.0");
            JavaModel.Expr next = new JavaModel.Binary(step.increment() ? "+" : "-", read(place), one);
            write(place, sink(place, next, type, type), stmts);
        }
        locals.pop();
        emit(stmts, pre, out);
    }

    /** Adds {@code stmts} to {@code out}, in a block of their own if they declared temporaries. */
    private static void emit(List<JavaModel.Stmt> stmts, List<JavaModel.Stmt> pre, List<JavaModel.Stmt> out) {
        if (pre.isEmpty()) {
            out.addAll(stmts);
        } else {
            out.add(new JavaModel.Block(stmts));
        }
    }

    private void listMutation(Expr.MethodCall call, List<JavaModel.Stmt> out) {
        List<JavaModel.Stmt> pre = new ArrayList<>();
        locals.push();
        Place place = place(call.target(), pre);
        Type.ListOf type = (Type.ListOf) analysis.type(call.target());
        List<JavaModel.Stmt> stmts = new ArrayList<>(pre);
        JavaModel.Expr description = new Atom(javaString(describe(call.target())));
        if (!shared(place)) {
            stmts.add(new JavaModel.ExprStmt(mutation(call, read(place), type, description)));
        } else if (call.method().equals("clear")) {
            write(place, new JavaModel.New("ArrayList<>", List.of()), stmts);
        } else {
            String copy = locals.claim("copy");
            List<JavaModel.Stmt> block = new ArrayList<>();
            block.add(new JavaModel.Local(mapping.javaType(type), copy, new JavaModel.New("ArrayList<>", List.of(read(place)))));
            block.add(new JavaModel.ExprStmt(mutation(call, new Atom(copy), type, description)));
            write(place, new Atom(copy), block);
            stmts.add(new JavaModel.Block(block));
        }
        locals.pop();
        emit(stmts, pre, out);
    }

    private JavaModel.Expr mutation(Expr.MethodCall call, JavaModel.Expr list, Type.ListOf type, JavaModel.Expr description) {
        return switch (call.method()) {
            case "add" -> new Call(list, "add", List.of(boxedValue(call.args().get(0), type.element())));
            case "remove" -> builtin("removeAt", list, expr(call.args().get(0)), description);
            default -> new Call(list, "clear", List.of());
        };
    }

    /** The value of {@code expr} as the sink {@code place} of type {@code target} needs it. */
    private JavaModel.Expr sinkValue(Place place, Expr expr, Type target) {
        if (place instanceof VarPlace var && var.symbol().kind() != Symbol.Kind.SHARED_MW) {
            return storedValue(expr, target);
        }
        if (place instanceof FieldPlace) {
            return expr(expr);
        }
        return boxedValue(expr, target);
    }

    private JavaModel.Expr sink(Place place, JavaModel.Expr value, Type from, Type target) {
        boolean generic = !(place instanceof VarPlace var && var.symbol().kind() != Symbol.Kind.SHARED_MW)
                && !(place instanceof FieldPlace);
        return converted(value, from, target, generic);
    }

    /** A value stored in a Java variable of StarL type {@code target}: lists copied unless fresh. */
    private JavaModel.Expr storedValue(Expr expr, Type target) {
        JavaModel.Expr value = expr(expr);
        if (target instanceof Type.ListOf && !fresh(expr)) {
            return new JavaModel.New("ArrayList<>", List.of(value));
        }
        return converted(value, analysis.type(expr), target, false);
    }

    /** A value passed where Java expects the boxed type (a list element, a shared value). */
    private JavaModel.Expr boxedValue(Expr expr, Type target) {
        return converted(expr(expr), analysis.type(expr), target, true);
    }

    private JavaModel.Expr converted(JavaModel.Expr value, Type from, Type target, boolean generic) {
        if (target == Basic.FLOAT && from == Basic.INT) {
            if (value instanceof Atom atom && atom.text().matches("-?\\d{1,15}L")) {
                return new Atom(atom.text().substring(0, atom.text().length() - 1) + ".0");
            }
            return generic || boxed.contains(value) ? new JavaModel.Cast("double", value) : value;
        }
        return value;
    }

    private JavaModel.Expr unboxed(JavaModel.Expr value, Type type) {
        if (!boxed.contains(value)) {
            return value;
        }
        return new JavaModel.Cast(type == Basic.INT ? "long" : type == Basic.FLOAT ? "double" : "boolean", value);
    }

    /** True if the list {@code expr} evaluates to is a new one that nothing else refers to. */
    private boolean fresh(Expr expr) {
        return expr instanceof Expr.Call call && analysis.callee(call) instanceof FunctionSymbol;
    }

    private String describe(Expr list) {
        if (list instanceof Expr.Name name) {
            return name.name();
        }
        if (list instanceof Expr.Call call) {
            return call.name() + "()";
        }
        if (list instanceof Expr.Index index && index.target() instanceof Expr.Name name) {
            return name.name() + "[...]";
        }
        return "the list";
    }

    // ---- expressions --------------------------------------------------------------------

    private JavaModel.Expr expr(Expr expr) {
        if (expr instanceof Expr.IntLit lit) {
            return new Atom(lit.value() + "L");
        }
        if (expr instanceof Expr.FloatLit lit) {
            return new Atom(lit.text());
        }
        if (expr instanceof Expr.StringLit lit) {
            return stringLiteral(lit.value());
        }
        if (expr instanceof Expr.BoolLit lit) {
            return new Atom(Boolean.toString(lit.value()));
        }
        if (expr instanceof Expr.Name name) {
            return name(name);
        }
        if (expr instanceof Expr.Call call) {
            return call(call);
        }
        if (expr instanceof Expr.MethodCall call) {
            // An Int is a Java long everywhere: an int size would be an int in '- xs.size()' and
            // 'xs.size() + 1', which javac will not box where a Long is needed (a list's element).
            return new JavaModel.Cast("long", new Call(expr(call.target()), "size", List.of()));
        }
        if (expr instanceof Expr.Index index) {
            return index(index);
        }
        if (expr instanceof Expr.Field field) {
            return new Call(expr(field.target()), field.field(), List.of());
        }
        if (expr instanceof Expr.Unary unary) {
            return new JavaModel.Unary(unary.op().symbol(), expr(unary.operand()));
        }
        Expr.Binary binary = (Expr.Binary) expr;
        Type left = analysis.type(binary.left());
        Type right = analysis.type(binary.right());
        return binary(binary.op(), operand(binary.left(), right), left, operand(binary.right(), left), right);
    }

    /** An operand; an Int literal beside a Float is written as the Float it widens to ({@code 2.0}, not {@code 2L}). */
    private JavaModel.Expr operand(Expr expr, Type other) {
        if (expr instanceof Expr.IntLit lit && other == Basic.FLOAT && Math.abs(lit.value()) < (1L << 53)) {
            return new Atom(lit.value() + ".0");
        }
        return expr(expr);
    }

    private JavaModel.Expr name(Expr.Name name) {
        Symbol symbol = analysis.symbol(name);
        return switch (symbol.kind()) {
            case FLAG -> new Call(new Atom("ctx"), symbol.name(), List.of());
            case ENUM_CONSTANT -> mapping.enumConstant((Type.EnumType) symbol.type(), symbol.name());
            case SHARED_SW -> new Call(field(symbol), "snapshot", List.of());
            default -> variable(symbol);
        };
    }

    /** A variable's current value ({@code get()} for a sharedmw). */
    private JavaModel.Expr variable(Symbol symbol) {
        if (symbol.kind() == Symbol.Kind.SHARED_MW) {
            return boxedResult(new Call(field(symbol), "get", List.of()));
        }
        String local = locals.nameOf(symbol);
        return local != null ? new Atom(local) : field(symbol);
    }

    /**
     * A field by name, qualified with the program class's {@code this} where a local of the
     * same name hides it (which also reaches past an effect class's fields).
     */
    private JavaModel.Expr field(Symbol symbol) {
        String name = fieldNames.get(symbol);
        return qualifyFields || locals.isLive(name) ? new JavaModel.Select(new Atom(className + ".this"), name)
                : new Atom(name);
    }

    private JavaModel.Expr boxedResult(JavaModel.Expr expr) {
        boxed.add(expr);
        return expr;
    }

    private JavaModel.Expr index(Expr.Index index) {
        JavaModel.Expr position = expr(index.index());
        if (index.target() instanceof Expr.Name name && analysis.symbol(name).kind() == Symbol.Kind.SHARED_SW) {
            return boxedResult(new Call(field(analysis.symbol(name)), "get", List.of(position)));
        }
        return boxedResult(builtin("at", expr(index.target()), position, new Atom(javaString(describe(index.target())))));
    }

    private JavaModel.Expr binary(Expr.BinaryOp op, JavaModel.Expr left, Type leftType, JavaModel.Expr right,
                                  Type rightType) {
        boolean ints = leftType == Basic.INT && rightType == Basic.INT;
        switch (op) {
            case ADD -> {
                if (leftType == Basic.STRING || rightType == Basic.STRING) {
                    return concatenation(text(left, leftType), text(right, rightType));
                }
            }
            case DIVIDE -> {
                if (ints) {
                    return builtin("div", left, right);
                }
            }
            case REMAINDER -> {
                if (ints) {
                    return builtin("mod", left, right);
                }
            }
            case EQUAL, NOT_EQUAL -> {
                if (Type.isNumeric(leftType) || leftType == Basic.BOOL || leftType instanceof Type.EnumType) {
                    return new JavaModel.Binary(op.symbol(), unboxed(left, leftType), unboxed(right, rightType));
                }
                JavaModel.Expr equals = new Call(left, "equals", List.of(right));
                return op == Expr.BinaryOp.EQUAL ? equals : new JavaModel.Unary("!", equals);
            }
            default -> {
            }
        }
        return new JavaModel.Binary(op.symbol(), left, right);
    }

    /**
     * {@code left + right} for strings. javac folds the constants of one concatenation into
     * one constant (a folded literal, or the recipe of an invokedynamic), which may not
     * exceed the constant pool's 65,535 bytes: past {@link #CONCATENATED_CONSTANT_CHARS}
     * characters, each operand that holds constants becomes a concatenation of its own.
     */
    private JavaModel.Expr concatenation(JavaModel.Expr left, JavaModel.Expr right) {
        int leftChars = constantChars(left);
        int rightChars = constantChars(right);
        if (leftChars + rightChars > CONCATENATED_CONSTANT_CHARS) {
            left = leftChars == 0 ? left : separate(left);
            right = rightChars == 0 ? right : separate(right);
            leftChars = 0;
            rightChars = 0;
        }
        JavaModel.Expr result = new JavaModel.Binary("+", left, right);
        constantChars.put(result, leftChars + rightChars);
        return result;
    }

    /** Characters of constants {@code expr} adds to a concatenation it is part of. */
    private int constantChars(JavaModel.Expr expr) {
        Integer known = constantChars.get(expr);
        if (known != null) {
            return known;
        }
        if (expr instanceof Atom atom && !atom.text().isEmpty()
                && !Character.isJavaIdentifierStart(atom.text().charAt(0))) {
            return atom.text().length();
        }
        if (expr instanceof Atom atom && (atom.text().equals("true") || atom.text().equals("false"))) {
            return 5;
        }
        return 0;
    }

    /** {@code expr} as a value javac does not fold into the concatenation around it. */
    private JavaModel.Expr separate(JavaModel.Expr expr) {
        if (expr instanceof Atom atom && atom.text().startsWith("\"")) {
            return new Atom(textConstant(atom.text()));
        }
        return new Call(new Atom("String"), "valueOf", List.of(expr));
    }

    /** A string literal: as it is if short, else a text constant of the class. */
    private JavaModel.Expr stringLiteral(String value) {
        String literal = javaString(value);
        return value.length() <= INLINE_LITERAL_CHARS ? new Atom(literal) : new Atom(textConstant(literal));
    }

    /**
     * The name of a static field holding the text of {@code literal} (a Java string
     * literal), built when the class is initialised: not a constant, so javac neither folds
     * it into a longer one nor keeps it whole in the constant pool.
     */
    private String textConstant(String literal) {
        String known = texts.get(literal);
        if (known != null) {
            return known;
        }
        String name = "text" + (texts.size() + 1);
        texts.put(literal, name);
        textFields.add(new JavaModel.Field(null, "private static final", "String", name,
                text(unquote(literal))));
        return name;
    }

    /** The value of a Java string literal made by {@link #javaString}. */
    private static String unquote(String literal) {
        StringBuilder value = new StringBuilder(literal.length());
        for (int i = 1; i < literal.length() - 1; i++) {
            char c = literal.charAt(i);
            if (c != '\\') {
                value.append(c);
                continue;
            }
            char next = literal.charAt(++i);
            switch (next) {
                case 'n' -> value.append('\n');
                case 'r' -> value.append('\r');
                case 't' -> value.append('\t');
                case 'u' -> {
                    value.append((char) Integer.parseInt(literal.substring(i + 1, i + 5), 16));
                    i += 4;
                }
                default -> value.append(next);
            }
        }
        return value.toString();
    }

    /**
     * An expression of any text that is not a compile-time constant: {@code String.join}
     * over literal pieces short enough for the constant pool, evaluated where it stands.
     */
    private static JavaModel.Expr text(String value) {
        List<JavaModel.Expr> pieces = new ArrayList<>();
        pieces.add(new Atom("\"\""));
        for (int from = 0; from < value.length(); from += TEXT_PIECE_CHARS) {
            pieces.add(new Atom(javaString(value.substring(from, Math.min(value.length(), from + TEXT_PIECE_CHARS)))));
        }
        return new Call(new Atom("String"), "join", pieces, true);
    }

    /** An operand of string concatenation: Floats, positions and lists as StarL writes them. */
    private JavaModel.Expr text(JavaModel.Expr value, Type type) {
        if (type == Basic.STRING || type == Basic.INT || type == Basic.BOOL) {
            return value;
        }
        return builtin("str", value);
    }

    private JavaModel.Expr builtin(String name, JavaModel.Expr... args) {
        usesBuiltins = true;
        return new Call(null, name, List.of(args));
    }

    private JavaModel.Expr call(Expr.Call call) {
        Object callee = analysis.callee(call);
        if (callee instanceof FunctionSymbol target) {
            List<JavaModel.Expr> args = new ArrayList<>();
            for (int i = 0; i < call.args().size(); i++) {
                args.add(storedValue(call.args().get(i), target.params().get(i).type()));
            }
            return new Call(null, methodNames.get(target), args);
        }
        Builtin builtin = (Builtin) callee;
        List<JavaModel.Expr> args = call.args().stream().map(this::expr).toList();
        Atom ctx = new Atom("ctx");
        return switch (builtin) {
            case GET_ID, NUM_BOTS, GET_TIME, GET_POS, GET_INPUT, GET_OBSTACLES, PLATFORM, RANDOM ->
                    new Call(ctx, builtin.starlName(), List.of());
            case LEADER -> {
                usesCoordination = true;
                yield new Call(ctx, "leader", List.of());
            }
            case BARRIER, PROPOSE, DECIDED, DECISION -> {
                usesCoordination = true;
                yield new Call(ctx, builtin.starlName(), args);
            }
            case DO_REACH_AVOID -> {
                boolean none = call.args().get(1) instanceof Expr.IntLit;
                yield new Call(ctx, "doReachAvoid", none ? List.of(args.get(0)) : args);
            }
            case UNION -> builtin("union", unsafeSet(call, 0, args), unsafeSet(call, 1, args));
            case WITHIN -> new Call(ctx, "within", List.of(args.get(0), unsafeSet(call, 1, args), args.get(2)));
            case LOG -> {
                Type type = analysis.type(call.args().get(0));
                yield new Call(ctx, "log", List.of(type == Basic.STRING ? args.get(0) : builtin("str", args.get(0))));
            }
            default -> builtin(builtin.starlName(), args.toArray(JavaModel.Expr[]::new));
        };
    }

    /** Argument {@code i}, an unsafe set: the literal 0 is the empty set. */
    private JavaModel.Expr unsafeSet(Expr.Call call, int i, List<JavaModel.Expr> args) {
        if (call.args().get(i) instanceof Expr.IntLit) {
            mapping.require("org.starl.runtime.geom.Obstacles");
            return new Atom("Obstacles.NONE");
        }
        return args.get(i);
    }

    // ---- text ---------------------------------------------------------------------------

    /** A Java string literal for {@code value}. */
    static String javaString(String value) {
        StringBuilder text = new StringBuilder("\"");
        for (char c : value.toCharArray()) {
            switch (c) {
                case '"' -> text.append("\\\"");
                case '\\' -> text.append("\\\\");
                case '\n' -> text.append("\\n");
                case '\r' -> text.append("\\r");
                case '\t' -> text.append("\\t");
                default -> {
                    if (c < ' ' || c > '~') {
                        text.append(String.format("\\u%04x", (int) c));
                    } else {
                        text.append(c);
                    }
                }
            }
        }
        return text.append('"').toString();
    }

    private static String escapeJavadoc(String text) {
        return text.replace("*/", "*&#47;").replace("\\u", "\\\\u");
    }
}
