package org.starl.lang.gen;

import java.util.Arrays;
import java.util.List;

/**
 * How the generated Java is spelled: prints a {@link JavaModel.Unit} with four-space
 * indentation, its declarations and statements here and its expressions and types through
 * {@link JavaExprPrinter}, and notes the StarL line of every Java line it prints.
 */
final class JavaEmitter {
    private static final String INDENT = "    ";
    private static final String[] INDENTS = new String[24];

    static {
        for (int i = 0; i < INDENTS.length; i++) {
            INDENTS[i] = INDENT.repeat(i);
        }
    }
    private final StringBuilder out = new StringBuilder(4096);
    private final JavaExprPrinter exprs = new JavaExprPrinter(JavaEmitter::indent);
    private int depth;
    /** The StarL line of each Java line printed so far. */
    private int[] starlLines = new int[256];
    private int javaLines;
    /** The StarL line of what is being printed; 0 outside any located statement. */
    private int starlLine;

    /** The Java source and the StarL line of each of its lines. */
    record Output(String source, LineMap starlLines) {
    }

    static Output emit(JavaModel.Unit unit, List<String> header) {
        JavaEmitter emitter = new JavaEmitter();
        emitter.unit(unit, header);
        return new Output(emitter.out.toString(), LineMap.of(Arrays.copyOf(emitter.starlLines, emitter.javaLines)));
    }

    private void unit(JavaModel.Unit unit, List<String> header) {
        header.forEach(line -> line("// " + JavaLiterals.comment(line)));
        line("package " + unit.packageName() + ";");
        line("");
        unit.staticImports().forEach(name -> line("import static " + name + ".*;"));
        if (!unit.staticImports().isEmpty()) {
            line("");
        }
        unit.imports().forEach(name -> line("import " + name + ";"));
        line("");
        type(unit.type());
    }

    private void type(JavaModel.Class type) {
        line("/**");
        type.javadoc().forEach(text -> line(" * " + JavaLiterals.comment(text)));
        line(" */");
        line("public final class " + type.name() + " extends " + type.superclass() + " {");
        depth++;
        for (JavaModel.Enum e : type.enums()) {
            line("/** " + JavaLiterals.comment(e.comment()) + " */");
            enumType(e);
            line("");
        }
        fields(type.fields());
        if (!type.fields().isEmpty()) {
            line("");
        }
        JavaModel.Constructor ctor = type.constructor();
        line("/** The program for one robot, whose built-ins are {@code ctx}. */");
        line(modifiers(ctor.modifiers()) + ctor.name() + "(" + params(ctor.params()) + ") {");
        body(ctor.body());
        line("}");
        methods(type.methods());
        for (JavaModel.Nested nested : type.nested()) {
            line("");
            line("/** " + JavaLiterals.comment(nested.comment()) + " */");
            line(modifiers(nested.modifiers()) + "class " + nested.name()
                    + (nested.superclass() == null ? "" : " extends " + nested.superclass())
                    + (nested.interfaces().isEmpty() ? "" : " implements " + String.join(", ", nested.interfaces()))
                    + " {");
            depth++;
            fields(nested.fields());
            if (!nested.fields().isEmpty() && !nested.methods().isEmpty()) {
                line("");
            }
            if (nested.constructor() != null) {
                JavaModel.Constructor own = nested.constructor();
                line(modifiers(own.modifiers()) + own.name() + "(" + params(own.params()) + ") {");
                body(own.body());
                line("}");
                line("");
            }
            boolean first = true;
            for (JavaModel.Method method : nested.methods()) {
                if (!first) {
                    line("");
                }
                first = false;
                method(method);
            }
            depth--;
            line("}");
        }
        depth--;
        line("}");
    }

    private void fields(List<JavaModel.Field> fields) {
        for (JavaModel.Field field : fields) {
            if (field.comment() != null) {
                line("/** " + JavaLiterals.comment(field.comment()) + " */");
            }
            line(modifiers(field.modifiers()) + JavaExprPrinter.type(field.type()) + " " + field.name()
                    + (field.init() == null ? "" : " = " + expr(field.init(), 0)) + ";");
        }
    }

    private void methods(List<JavaModel.Method> methods) {
        for (JavaModel.Method method : methods) {
            line("");
            method(method);
        }
    }

    private void method(JavaModel.Method method) {
        if (method.comment() != null) {
            line("// " + JavaLiterals.comment(method.comment()));
        }
        if (method.override()) {
            line("@Override");
        }
        line(modifiers(method.modifiers()) + JavaExprPrinter.type(method.result()) + " " + method.name() + "("
                + params(method.params()) + ") {");
        body(method.body());
        line("}");
    }

    /** The modifiers, each followed by a space. */
    private static String modifiers(JavaModel.Modifiers modifiers) {
        return switch (modifiers) {
            case NONE -> "";
            case FINAL -> "final ";
            case PRIVATE -> "private ";
            case PRIVATE_FINAL -> "private final ";
            case PRIVATE_STATIC_FINAL -> "private static final ";
            case PUBLIC -> "public ";
        };
    }

    private void enumType(JavaModel.Enum e) {
        if (e.table() != null) {
            enumTable(e);
            return;
        }
        List<String> renamed = new java.util.ArrayList<>();
        for (int i = 0; i < e.constants().size(); i++) {
            if (!e.constants().get(i).equals(e.starlNames().get(i))) {
                renamed.add(e.constants().get(i));
            }
        }
        if (renamed.isEmpty()) {
            line("enum " + e.name() + " { " + String.join(", ", e.constants()) + " }");
            return;
        }
        // A constant renamed because it is a Java keyword still prints under its StarL name.
        line("enum " + e.name() + " {");
        depth++;
        line(String.join(", ", e.constants()) + ";");
        line("");
        line("@Override");
        line("public String toString() {");
        depth++;
        for (String constant : renamed) {
            line("if (this == " + constant + ") {");
            depth++;
            line("return \"" + e.starlNames().get(e.constants().indexOf(constant)) + "\";");
            depth--;
            line("}");
        }
        line("return name();");
        depth--;
        line("}");
        depth--;
        line("}");
    }

    /** An enum with too many values for a Java enum (whose class initialiser would be too large). */
    private void enumTable(JavaModel.Enum e) {
        String name = e.name();
        line("static final class " + name + " {");
        depth++;
        line("/** The values, in declaration order. */");
        line("static final " + name + "[] VALUES = values(" + expr(e.table(), JavaExprPrinter.ASSIGNMENT) + ");");
        line("");
        line("private final String name;");
        line("");
        line("private " + name + "(String name) {");
        line(INDENT + "this.name = name;");
        line("}");
        line("");
        line("private static " + name + "[] values(String names) {");
        depth++;
        line("String[] split = names.split(\" \");");
        line(name + "[] values = new " + name + "[split.length];");
        line("for (int i = 0; i < split.length; i++) {");
        line(INDENT + "values[i] = new " + name + "(split[i]);");
        line("}");
        line("return values;");
        depth--;
        line("}");
        line("");
        line("@Override");
        line("public String toString() {");
        line(INDENT + "return name;");
        line("}");
        depth--;
        line("}");
    }

    private static String params(List<JavaModel.Param> params) {
        StringBuilder text = new StringBuilder();
        for (JavaModel.Param param : params) {
            if (text.length() > 0) {
                text.append(", ");
            }
            text.append(JavaExprPrinter.type(param.type())).append(' ').append(param.name());
        }
        return text.toString();
    }

    private void body(List<JavaModel.Stmt> stmts) {
        if (stmts.size() == 1) {
            int outer = starlLine;
            JavaModel.Stmt only = stmts.get(0);
            if (only instanceof JavaModel.Located located && located.stmt() instanceof JavaModel.Block) {
                starlLine = located.line();
                only = located.stmt();
            }
            if (only instanceof JavaModel.Block block) {
                // A block that is a whole body needs no braces of its own.
                body(block.body());
                starlLine = outer;
                return;
            }
        }
        depth++;
        stmts.forEach(this::stmt);
        depth--;
    }

    private void stmt(JavaModel.Stmt stmt) {
        if (stmt instanceof JavaModel.Located located) {
            int outer = starlLine;
            starlLine = located.line();
            stmt(located.stmt());
            starlLine = outer;
        } else if (stmt instanceof JavaModel.Local local) {
            line(JavaExprPrinter.type(local.type()) + " " + local.name() + " = " + expr(local.init(), 0) + ";");
        } else if (stmt instanceof JavaModel.ExprStmt e) {
            line(expr(e.expr(), 0) + ";");
        } else if (stmt instanceof JavaModel.If branch) {
            ifChain(branch, "if (");
        } else if (stmt instanceof JavaModel.While loop) {
            line("while (" + expr(loop.condition(), 0) + ") {");
            body(loop.body());
            line("}");
        } else if (stmt instanceof JavaModel.CountedFor loop) {
            line("for (long " + loop.var() + " = " + expr(loop.from(), 0) + ", " + loop.end() + " = " + expr(loop.to(), 0)
                    + "; " + loop.var() + " <= " + loop.end() + "; " + loop.var() + "++) {");
            body(loop.body());
            line("}");
        } else if (stmt instanceof JavaModel.Foreach loop) {
            line("for (" + JavaExprPrinter.type(loop.type()) + " " + loop.var() + " : " + expr(loop.iterable(), 0) + ") {");
            body(loop.body());
            line("}");
        } else if (stmt instanceof JavaModel.Return ret) {
            line(ret.value() == null ? "return;" : "return " + expr(ret.value(), 0) + ";");
        } else if (stmt instanceof JavaModel.Block block) {
            line("{");
            body(block.body());
            line("}");
        } else if (stmt instanceof JavaModel.Switch select) {
            String selector = expr(select.selector(), 0);
            line((select.returns() ? "return switch (" : "switch (") + selector + ") {");
            depth++;
            for (int i = 0; i < select.cases().size(); i++) {
                line("case " + i + " -> " + expr(select.cases().get(i), 0) + ";");
            }
            line("default -> throw new IllegalStateException(\"no case \" + " + selector + ");");
            depth--;
            line(select.returns() ? "};" : "}");
        } else if (stmt instanceof JavaModel.Comment comment) {
            line("// " + JavaLiterals.comment(comment.text()));
        }
    }

    private void ifChain(JavaModel.If branch, String opening) {
        line(opening + expr(branch.condition(), 0) + ") {");
        body(branch.then());
        List<JavaModel.Stmt> otherwise = branch.otherwise();
        if (otherwise == null) {
            line("}");
        } else if (otherwise.size() == 1 && unlocated(otherwise.get(0)) instanceof JavaModel.If next) {
            // An elseif: its line is its own.
            int outer = starlLine;
            if (otherwise.get(0) instanceof JavaModel.Located located) {
                starlLine = located.line();
            }
            ifChain(next, "} else if (");
            starlLine = outer;
        } else {
            line("} else {");
            body(otherwise);
            line("}");
        }
    }

    private static JavaModel.Stmt unlocated(JavaModel.Stmt stmt) {
        return stmt instanceof JavaModel.Located located ? located.stmt() : stmt;
    }

    /** The expression's text on the current line, in parentheses if its precedence is below {@code context}. */
    private String expr(JavaModel.Expr expr, int context) {
        return exprs.print(expr, depth, context);
    }

    private static String indent(int level) {
        return level < INDENTS.length ? INDENTS[level] : INDENT.repeat(level);
    }

    private void line(String text) {
        if (!text.isEmpty()) {
            out.append(indent(depth)).append(text);
        }
        out.append('\n');
        // Arguments on lines of their own are line breaks inside the text.
        int lines = 1;
        for (int i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) {
            lines++;
        }
        for (int i = 0; i < lines; i++) {
            if (javaLines == starlLines.length) {
                starlLines = Arrays.copyOf(starlLines, starlLines.length * 2);
            }
            starlLines[javaLines++] = starlLine;
        }
    }
}
