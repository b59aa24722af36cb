package org.starl.lang.gen;

import java.util.ArrayList;
import java.util.List;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.gen.JavaModel.Call;
import org.starl.lang.gen.JavaModel.Modifiers;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.Named;
import org.starl.lang.gen.JavaModel.Primitive;

/**
 * Puts the lowered items together into the program class: its constructor (which runs the
 * initialisers), {@code name()}, {@code blocks()} and the rest; and decides whether a large
 * program's blocks, initialisers or both go to inner classes ({@link ProgramParts}), each
 * with a constant pool of its own, in methods each well under the bytecode limit.
 */
final class ProgramClassAssembly {
    /** The class of the built-ins that generated code calls by their simple names. */
    private static final String BUILTINS = "org.starl.runtime.program.Builtins";
    private static final Named BLOCK_LIST = new Named("List", new Named("Block"));

    private final SourceFile source;
    private final String packageName;
    private final String className;
    private final TypeMapping mapping;
    private final ProgramParts parts;

    ProgramClassAssembly(SourceFile source, String packageName, String className, TypeMapping mapping,
                         ProgramParts parts) {
        this.source = source;
        this.packageName = packageName;
        this.className = className;
        this.mapping = mapping;
        this.parts = parts;
    }

    /** What else the class needs besides its items: its text constants and which runtime services it uses. */
    record Extras(List<JavaModel.Field> textFields, boolean usesBuiltins, boolean usesCoordination) {
    }

    JavaModel.Unit unit(List<JavaModel.Enum> enums, ItemLowering.LoweredItems items, Extras extras) {
        mapping.require("java.util.List");
        // Not List.of: compiled programs run on Android API level 26 too, which lacks it.
        mapping.require("org.starl.runtime.util.Lists");
        mapping.require("org.starl.runtime.program.AppContext");
        mapping.require("org.starl.runtime.program.Block");
        mapping.require("org.starl.runtime.program.StarlProgram");

        List<JavaModel.Field> fieldList = items.fields();
        List<JavaModel.Stmt> initialisers = items.initialisers();
        List<ProgramParts.BlockCode> blocks = items.blocks();
        List<JavaModel.Method> functionMethods = items.functions();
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
        boolean splitBlocks = blocks.size() > ProgramParts.BLOCKS_LISTED_BY_REFERENCE
                || blocksSize + initialiserSize + functionsSize > CodeSize.CLASS_BUDGET;
        boolean splitInitialisers = initialiserSize > CodeSize.METHOD_BUDGET
                || initialiserSize + functionsSize + (splitBlocks ? 0 : blocksSize) > CodeSize.CLASS_BUDGET;

        List<JavaModel.Stmt> constructor = new ArrayList<>();
        constructor.add(new JavaModel.ExprStmt(new JavaModel.SuperCall(List.of(new Name("ctx")))));
        List<JavaModel.Method> methodList = new ArrayList<>();
        methodList.add(new JavaModel.Method(null, true, Modifiers.PUBLIC, new Named("String"), "name", List.of(),
                List.of(new JavaModel.Return(new JavaModel.StringLit(source.programName())))));
        if (!splitInitialisers) {
            constructor.addAll(initialisers);
        } else {
            fieldList = splitInitialisers(fieldList, initialisers, constructor);
        }
        List<JavaModel.Method> blockMethods = new ArrayList<>();
        methodList.add(new JavaModel.Method(null, true, Modifiers.PUBLIC, BLOCK_LIST, "blocks", List.of(),
                blocksBody(blocks, splitBlocks, blockMethods)));
        if (extras.usesCoordination()) {
            methodList.add(new JavaModel.Method(null, true, Modifiers.PUBLIC, Primitive.BOOLEAN, "usesCoordination",
                    List.of(), List.of(new JavaModel.Return(new JavaModel.BoolLit(true)))));
        }
        methodList.addAll(blockMethods);
        methodList.addAll(functionMethods);
        List<JavaModel.Field> allFields = new ArrayList<>(extras.textFields());
        allFields.addAll(parts.spreadFields(fieldList));
        JavaModel.Class type = new JavaModel.Class(
                List.of("The StarL program {@code " + source.programName() + "}, compiled from {@code "
                        + Lowering.fileName(source) + "}."),
                className, "StarlProgram", enums, allFields,
                new JavaModel.Constructor(Modifiers.PUBLIC, className, List.of(new JavaModel.Param(new Named("AppContext"), "ctx")),
                        constructor),
                methodList, parts.nested());
        return new JavaModel.Unit(packageName, mapping.imports(),
                extras.usesBuiltins() ? List.of(BUILTINS) : List.of(), type);
    }

    /** Moves every initialiser to the parts' classes, the constructor calling them; returns the fields without initial values. */
    private List<JavaModel.Field> splitInitialisers(List<JavaModel.Field> fieldList, List<JavaModel.Stmt> initialisers,
                                                    List<JavaModel.Stmt> constructor) {
        List<JavaModel.Field> split = new ArrayList<>();
        List<JavaModel.Stmt> all = new ArrayList<>();
        for (JavaModel.Field field : fieldList) {
            // Java's default values are StarL's zeroes for Int, Float and Bool; the others are set first.
            boolean primitive = field.type() == Primitive.LONG || field.type() == Primitive.DOUBLE
                    || field.type() == Primitive.BOOLEAN;
            if (field.init() != null && !primitive) {
                all.add(new JavaModel.ExprStmt(new JavaModel.Assign(new Name(field.name()), field.init())));
            }
            split.add(new JavaModel.Field(field.comment(), Modifiers.PRIVATE, field.type(), field.name(), null));
        }
        all.addAll(initialisers);
        constructor.addAll(parts.partClasses("Initialiser", "the initialisers of the variables, in source order", all));
        return split;
    }

    /** The body of {@code blocks()}: a list of the blocks, or if {@code split} their inner classes listing theirs. */
    private List<JavaModel.Stmt> blocksBody(List<ProgramParts.BlockCode> blocks, boolean split,
                                            List<JavaModel.Method> blockMethods) {
        List<JavaModel.Stmt> blocksBody = new ArrayList<>();
        if (!split) {
            List<JavaModel.Expr> registrations = new ArrayList<>();
            for (ProgramParts.BlockCode block : blocks) {
                registrations.add(block.registration(new JavaModel.MethodRef(new JavaModel.This(null), block.guard()),
                        new JavaModel.MethodRef(new JavaModel.This(null), block.effect())));
                blockMethods.addAll(block.methods());
            }
            blocksBody.add(new JavaModel.Return(new Call(new Name("Lists"), "of", registrations, !registrations.isEmpty())));
        } else {
            mapping.require("java.util.ArrayList");
            blocksBody.add(new JavaModel.Local(BLOCK_LIST, "blocks", new JavaModel.New(Named.diamond("ArrayList"), List.of())));
            parts.blockGroups(blocks, blocksBody);
            blocksBody.add(new JavaModel.Return(new Call(new Name("Lists"), "copyOf", List.of(new Name("blocks")))));
        }
        return blocksBody;
    }
}
