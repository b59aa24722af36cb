package org.starl.lang.gen;

import java.util.List;
import org.starl.lang.check.Analysis;
import org.starl.lang.diag.SourceFile;

/**
 * Decides what Java a checked program becomes (the {@link JavaModel}); spelling it is the
 * emitter's job. It wires the lowering's parts, each one job, and runs them in order:
 * <ul>
 *   <li>{@link ItemLowering}: enums, variables, shared variables, functions and blocks;</li>
 *   <li>{@link StmtLowering}: statements; {@link PlaceLowering}: what they write;</li>
 *   <li>{@link ExprLowering}: expressions; {@link TextLowering}: long texts;</li>
 *   <li>{@link ProgramNames}: the Java names of the program's things;</li>
 *   <li>{@link ProgramClassAssembly}: the program class from its members, and
 *       {@link ProgramParts}: where a program too large for one class goes, as
 *       {@link CodeSize} estimates it.</li>
 * </ul>
 */
final class Lowering {
    private final ProgramNames names;
    private final TextLowering texts = new TextLowering();
    private final ExprLowering exprs;
    private final ItemLowering items;
    private final ProgramClassAssembly assembly;

    Lowering(Analysis analysis, SourceFile source, String packageName) {
        TypeMapping mapping = new TypeMapping();
        this.names = new ProgramNames(source.programName());
        ProgramParts parts = new ProgramParts(names.className(), names.types(), mapping);
        this.exprs = new ExprLowering(analysis, names, mapping, texts);
        PlaceLowering places = new PlaceLowering(analysis, exprs, mapping, names.locals());
        StmtLowering stmts = new StmtLowering(analysis, exprs, places, mapping, names.locals());
        this.items = new ItemLowering(analysis, source, names, mapping, exprs, stmts, parts);
        this.assembly = new ProgramClassAssembly(source, packageName, names.className(), mapping, parts);
    }

    String className() {
        return names.className();
    }

    JavaModel.Unit lower() {
        List<JavaModel.Enum> enums = items.enums();
        ItemLowering.LoweredItems lowered = items.items();
        return assembly.unit(enums, lowered,
                new ProgramClassAssembly.Extras(texts.textFields(), exprs.usesBuiltins(), exprs.usesCoordination()));
    }

    /** The file name of {@code source}, without its directories. */
    static String fileName(SourceFile source) {
        String name = source.name().replace('\\', '/');
        return name.substring(name.lastIndexOf('/') + 1);
    }
}
