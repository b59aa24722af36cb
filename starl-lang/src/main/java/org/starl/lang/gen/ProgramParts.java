package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.starl.lang.gen.JavaModel.Call;
import org.starl.lang.gen.JavaModel.Modifiers;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.Named;
import org.starl.lang.gen.JavaModel.Primitive;

/**
 * Where the code of a large program goes: the inner classes and methods it is split into
 * so that no method passes the class-file format's 64 KB of bytecode and no class its
 * 65,535 constants or fields, as {@link CodeSize} estimates them. A small program is one
 * class and never meets this; {@link ProgramClassAssembly} and {@link ItemLowering} decide what is too large.
 */
final class ProgramParts {
    /** The most blocks a class holds: each costs a few constant-pool entries and a case of its dispatch. */
    static final int BLOCKS_PER_CLASS = 500;
    /**
     * The most blocks listed with method references ({@code this::moveGuard}): javac's time
     * to attribute method references grows faster than their number, so a program with more
     * blocks dispatches through a switch.
     */
    static final int BLOCKS_LISTED_BY_REFERENCE = 200;
    /** The most variables one class holds as fields: each costs constant-pool entries, and a class may have 65,535 fields. */
    static final int FIELDS_PER_CLASS = 20_000;

    private final String className;
    private final JavaNames.Space types;
    private final TypeMapping mapping;
    private final List<JavaModel.Nested> nested = new ArrayList<>();
    /** The holder classes of variables past the first {@link #FIELDS_PER_CLASS} (index 0 stands for the program class). */
    private final List<String> holders = new ArrayList<>();
    private int variables;

    /**
     * @param types the names of the program's nested types, which the parts' classes share
     */
    ProgramParts(String className, JavaNames.Space types, TypeMapping mapping) {
        this.className = className;
        this.types = types;
        this.mapping = mapping;
    }

    /** The inner classes made so far, in order. */
    List<JavaModel.Nested> nested() {
        return nested;
    }

    /** A block's code: its guard and effect methods, and what they cost their class. */
    record BlockCode(String starlName, boolean atomic, String guard, String effect,
                     List<JavaModel.Method> methods, int size) {

        /** The block as {@code blocks()} lists it: guard and effect are {@code guardArg} and {@code effectArg}. */
        JavaModel.Expr registration(JavaModel.Expr guardArg, JavaModel.Expr effectArg) {
            JavaModel.Expr name = new JavaModel.StringLit(starlName);
            return atomic ? new JavaModel.New(new Named("Block"), List.of(name, guardArg, effectArg, new JavaModel.BoolLit(true)))
                    : new Call(new Name("Block"), "of", List.of(name, guardArg, effectArg));
        }
    }

    /** The Java name of the next top-level variable, named {@code field} in its class: in the program's or a holder's. */
    String variable(String field) {
        int holder = variables++ / FIELDS_PER_CLASS;
        if (holder == holders.size()) {
            holders.add(holder == 0 ? null : types.claim("Variables" + (holder + 1)));
        }
        return holder == 0 ? field : holderField(holder) + "." + field;
    }

    /**
     * Puts {@code stmts} into inner classes named like {@code name}, each with a {@code run()}
     * that runs its share in order, and returns the statements that run them all.
     */
    List<JavaModel.Stmt> partClasses(String name, String what, List<JavaModel.Stmt> stmts) {
        List<JavaModel.Stmt> calls = new ArrayList<>();
        for (List<JavaModel.Stmt> share : pack(stmts, CodeSize.CLASS_BUDGET)) {
            String part = types.claim(name + (calls.size() + 1));
            nested.add(new JavaModel.Nested("Part of " + what + ".", part, List.of(context(Modifiers.PRIVATE_FINAL)),
                    partMethods(share)));
            calls.add(new JavaModel.ExprStmt(new Call(new JavaModel.New(new Named(part), List.of()), "run", List.of())));
        }
        return calls;
    }

    /** {@code run()} over {@code stmts}, itself or through {@code part1()}, {@code part2()} ... if they are too many for one method. */
    private static List<JavaModel.Method> partMethods(List<JavaModel.Stmt> stmts) {
        List<List<JavaModel.Stmt>> parts = pack(stmts, CodeSize.METHOD_BUDGET);
        List<JavaModel.Method> result = new ArrayList<>();
        if (parts.size() == 1) {
            result.add(new JavaModel.Method(null, false, Modifiers.NONE, Primitive.VOID, "run", List.of(), parts.get(0)));
            return result;
        }
        List<JavaModel.Stmt> run = new ArrayList<>();
        for (int i = 1; i <= parts.size(); i++) {
            run.add(new JavaModel.ExprStmt(new Call(null, "part" + i, List.of())));
        }
        result.add(new JavaModel.Method(null, false, Modifiers.NONE, Primitive.VOID, "run", List.of(), run));
        for (int i = 1; i <= parts.size(); i++) {
            result.add(new JavaModel.Method(null, false, Modifiers.PRIVATE, Primitive.VOID, "part" + i, List.of(), parts.get(i - 1)));
        }
        return result;
    }

    /** Statements in order, in runs of at most {@code budget} units (a heavier statement has a run of its own). */
    static List<List<JavaModel.Stmt>> pack(List<JavaModel.Stmt> stmts, int budget) {
        List<List<JavaModel.Stmt>> runs = new ArrayList<>();
        List<JavaModel.Stmt> run = new ArrayList<>();
        int size = 0;
        for (JavaModel.Stmt stmt : stmts) {
            int own = CodeSize.of(stmt);
            if (!run.isEmpty() && size + own > budget) {
                runs.add(run);
                run = new ArrayList<>();
                size = 0;
            }
            run.add(stmt);
            size += own;
        }
        if (!run.isEmpty() || runs.isEmpty()) {
            runs.add(run);
        }
        return runs;
    }

    /**
     * The blocks of a large program, in inner classes of at most {@link #BLOCKS_PER_CLASS}.
     * An instance of such a class stands for one of its blocks (its number in the class) and
     * is that block's guard ({@code getAsBoolean}) and effect ({@code run}), through a
     * switch; any instance lists the class's blocks with {@code addTo(blocks)}.
     */
    void blockGroups(List<BlockCode> blocks, List<JavaModel.Stmt> blocksBody) {
        mapping.require("java.util.function.BooleanSupplier");
        int from = 0;
        while (from < blocks.size()) {
            int to = from;
            int size = 0;
            while (to < blocks.size() && to - from < BLOCKS_PER_CLASS
                    && (to == from || size + blocks.get(to).size() <= CodeSize.CLASS_BUDGET)) {
                size += blocks.get(to).size();
                to++;
            }
            String group = types.claim("Blocks" + (from + 1));
            List<JavaModel.Stmt> adds = new ArrayList<>();
            List<JavaModel.Expr> guards = new ArrayList<>();
            List<JavaModel.Expr> effects = new ArrayList<>();
            List<JavaModel.Method> blockMethods = new ArrayList<>();
            for (int k = from; k < to; k++) {
                BlockCode block = blocks.get(k);
                Name one = new Name("one");
                adds.add(new JavaModel.Block(List.of(
                        new JavaModel.Local(new Named(group), "one", new JavaModel.New(new Named(group),
                                List.of(new JavaModel.IntLit(k - from)))),
                        new JavaModel.ExprStmt(new Call(new Name("blocks"), "add", List.of(block.registration(one, one)))))));
                guards.add(new Call(null, block.guard(), List.of()));
                effects.add(new Call(null, block.effect(), List.of()));
                blockMethods.addAll(block.methods());
            }
            List<JavaModel.Method> groupMethods = new ArrayList<>();
            groupMethods.add(new JavaModel.Method(null, true, Modifiers.PUBLIC, Primitive.BOOLEAN, "getAsBoolean", List.of(),
                    List.of(new JavaModel.Switch(new Name("block"), guards, true))));
            groupMethods.add(new JavaModel.Method(null, true, Modifiers.PUBLIC, Primitive.VOID, "run", List.of(),
                    List.of(new JavaModel.Switch(new Name("block"), effects, false))));
            groupMethods.add(new JavaModel.Method(null, false, Modifiers.NONE, Primitive.VOID, "addTo",
                    List.of(new JavaModel.Param(new Named("List", new Named("Block")), "blocks")), adds));
            groupMethods.addAll(blockMethods);
            nested.add(new JavaModel.Nested("Blocks " + (from + 1) + " to " + to + " in source order; an instance is one of them.",
                    Modifiers.PRIVATE_FINAL, group, null, List.of("BooleanSupplier", "Runnable"),
                    List.of(context(Modifiers.PRIVATE_FINAL),
                            new JavaModel.Field("The block's number in this class.", Modifiers.PRIVATE_FINAL, Primitive.INT,
                                    "block", null)),
                    new JavaModel.Constructor(Modifiers.NONE, group, List.of(new JavaModel.Param(Primitive.INT, "block")),
                            List.of(new JavaModel.ExprStmt(new JavaModel.Assign(new JavaModel.Select(new JavaModel.This(null),
                                    "block"), new Name("block"))))),
                    groupMethods));
            blocksBody.add(new JavaModel.ExprStmt(new Call(new JavaModel.New(new Named(group), List.of(new JavaModel.IntLit(0))), "addTo",
                    List.of(new Name("blocks")))));
            from = to;
        }
    }

    /** The field of the program that holds the variables of holder class {@code holder} (from 1). */
    private static String holderField(int holder) {
        return "variables" + (holder + 1);
    }

    /**
     * The program's fields: its first {@link #FIELDS_PER_CLASS} variables are its own; the
     * others are fields of static nested classes, one object each, that the program holds in
     * fields such as {@code variables2} (the simulator's viewer looks into them too).
     */
    List<JavaModel.Field> spreadFields(List<JavaModel.Field> fields) {
        List<JavaModel.Field> own = new ArrayList<>();
        List<List<JavaModel.Field>> held = new ArrayList<>();
        for (JavaModel.Field field : fields) {
            int dot = field.name().indexOf('.');
            if (dot < 0) {
                own.add(field);
                continue;
            }
            int holder = Integer.parseInt(field.name().substring("variables".length(), dot)) - 1;
            while (held.size() < holder) {
                held.add(new ArrayList<>());
            }
            held.get(holder - 1).add(new JavaModel.Field(field.comment(), field.modifiers(), field.type(),
                    field.name().substring(dot + 1), field.init()));
        }
        for (int holder = 1; holder <= held.size(); holder++) {
            String type = holders.get(holder);
            int first = holder * FIELDS_PER_CLASS + 1;
            String range = "Variables " + first + " to " + (first + held.get(holder - 1).size() - 1);
            nested.add(new JavaModel.Nested(range + " in source order: a class holds at most " + FIELDS_PER_CLASS
                    + " fields of them.", Modifiers.PRIVATE_STATIC_FINAL, type, null, List.of(), held.get(holder - 1), null,
                    List.of()));
            own.add(new JavaModel.Field(range + ".", Modifiers.PRIVATE_FINAL, new Named(type), holderField(holder),
                    new JavaModel.New(new Named(type), List.of())));
        }
        return own;
    }

    /**
     * The classes of a frame ({@link ItemLowering} says what it is): the top-level statements of
     * {@code body} in parts {@code part1()}, {@code part2()} ..., nested bodies too large for
     * a method in methods of their own ({@link BodyParts}), in one class or, if too large for
     * one class's constant pool, a chain of classes each extending the one before; the first
     * declares the {@code frame} fields, the last runs all parts. Returns the body that calls it.
     */
    List<JavaModel.Stmt> frame(String base, String what, List<JavaModel.Field> frame, List<JavaModel.Param> params,
                               JavaModel.TypeRef resultType, boolean returns, List<JavaModel.Stmt> body) {
        boolean value = resultType != Primitive.VOID;
        // The frame's own fields (ctx, result, returned) are named like no local.
        Set<String> hoistedNames = new HashSet<>();
        frame.forEach(field -> hoistedNames.add(field.name()));
        BodyParts cutter = new BodyParts(hoistedNames, returns);
        List<BodyParts.Piece> pieces = cutter.pieces(body);
        // The pieces of each class, and the parts of each class: statements in runs of at most a method's budget.
        List<List<BodyParts.Piece>> classes = new ArrayList<>();
        List<BodyParts.Piece> current = new ArrayList<>();
        int size = 0;
        for (BodyParts.Piece piece : pieces) {
            if (!current.isEmpty() && size + piece.size() > CodeSize.CLASS_BUDGET) {
                classes.add(current);
                current = new ArrayList<>();
                size = 0;
            }
            current.add(piece);
            size += piece.size();
        }
        classes.add(current);
        JavaModel.Stmt leave = new JavaModel.Return(value ? new Name("result") : null);
        List<JavaModel.Stmt> run = new ArrayList<>();
        List<List<JavaModel.Method>> methodsOfClasses = new ArrayList<>();
        int part = 0;
        for (List<BodyParts.Piece> share : classes) {
            List<JavaModel.Method> methodList = new ArrayList<>();
            List<JavaModel.Stmt> stmts = new ArrayList<>();
            List<JavaModel.Method> inner = new ArrayList<>();
            for (BodyParts.Piece piece : share) {
                stmts.add(piece.stmt());
                inner.addAll(piece.methods());
            }
            for (List<JavaModel.Stmt> partBody : pack(stmts, CodeSize.METHOD_BUDGET)) {
                String name = "part" + ++part;
                methodList.add(new JavaModel.Method(null, false, Modifiers.NONE, Primitive.VOID, name, List.of(), partBody));
                run.addAll(cutter.call(name, leave));
            }
            methodList.addAll(inner);
            methodsOfClasses.add(methodList);
        }
        if (returns) {
            // After the last part, the check is the return itself.
            run.remove(run.size() - 1);
        }
        if (value) {
            run.add(leave);
        }
        List<JavaModel.Stmt> init = new ArrayList<>();
        for (JavaModel.Param param : params) {
            init.add(new JavaModel.ExprStmt(new JavaModel.Assign(new JavaModel.Select(new JavaModel.This(null), param.name()),
                    new Name(param.name()))));
        }
        // One class, or a chain of classes each extending the one before if the parts are too
        // large for one class's constant pool; the first declares the fields, the last runs all parts.
        String previous = null;
        for (int i = 0; i < methodsOfClasses.size(); i++) {
            boolean first = i == 0;
            boolean last = i == methodsOfClasses.size() - 1;
            String name = types.claim(methodsOfClasses.size() == 1 ? base : base + (i + 1));
            List<JavaModel.Method> methodList = new ArrayList<>(methodsOfClasses.get(i));
            if (last) {
                methodList.add(0, new JavaModel.Method(null, false, Modifiers.NONE, resultType, "run", List.of(), run));
            }
            String comment = methodsOfClasses.size() == 1 ? JavaNames.capitalised(what) + ", too large for one method, in parts."
                    : "Part " + (i + 1) + " of " + methodsOfClasses.size() + " of " + what + ", too large for one class.";
            JavaModel.Constructor constructor = null;
            if (!params.isEmpty()) {
                List<JavaModel.Stmt> ctorBody = first ? init : List.of(new JavaModel.ExprStmt(new JavaModel.SuperCall(
                        params.stream().<JavaModel.Expr>map(p -> new Name(p.name())).toList())));
                constructor = new JavaModel.Constructor(Modifiers.NONE, name, params, ctorBody);
            }
            nested.add(new JavaModel.Nested(comment, last ? Modifiers.PRIVATE_FINAL : Modifiers.PRIVATE, name, previous,
                    List.of(), first ? frame : List.of(), constructor, methodList));
            previous = name;
        }
        JavaModel.Expr call = new Call(new JavaModel.New(new Named(previous),
                params.stream().<JavaModel.Expr>map(p -> new Name(p.name())).toList()), "run", List.of());
        return List.of(value ? new JavaModel.Return(call) : new JavaModel.ExprStmt(call));
    }

    /**
     * An inner class's own {@code ctx}, read once from the program's: javac reaches the
     * inherited protected field from an inner class through a synthetic accessor method of
     * the program class, a new one at every use, which would fill its constant pool.
     */
    JavaModel.Field context(Modifiers modifiers) {
        return new JavaModel.Field(null, modifiers, new Named("AppContext"), "ctx",
                new JavaModel.Select(new JavaModel.This(className), "ctx"));
    }
}
