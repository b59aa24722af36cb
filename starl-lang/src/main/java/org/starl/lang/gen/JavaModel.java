package org.starl.lang.gen;

import java.util.List;

/**
 * What to generate, apart from how it is spelled: a small model of the one Java class a
 * program becomes. {@link Lowering} builds it from the checked AST; {@link JavaEmitter}
 * prints it.
 */
final class JavaModel {
    private JavaModel() {
    }

    /** The compilation unit. */
    record Unit(String packageName, List<String> imports, List<String> staticImports, Class type) {
    }

    /** The program class; {@code nested} are its inner classes, the parts of a large program. */
    record Class(List<String> javadoc, String name, String superclass, List<Enum> enums, List<Field> fields,
                 Constructor constructor, List<Method> methods, List<Nested> nested) {
    }

    /**
     * A nested enum type: its constants as Java names them and as StarL does. An enum too
     * large for a Java enum is a table instead ({@code table} is then the expression of its
     * names, space-separated, and {@code constants} is empty): a class whose values are
     * {@code VALUES[i]}.
     */
    record Enum(String comment, String name, List<String> constants, List<String> starlNames, Expr table) {
    }

    /**
     * An inner (non-static) class of the program class: it sees the program's fields and
     * methods. {@code heritage} ({@code extends ...}, {@code implements ...}) and
     * {@code constructor} may be null.
     */
    record Nested(String comment, String modifiers, String name, String heritage, List<Field> fields,
                  Constructor constructor, List<Method> methods) {
        Nested(String comment, String name, List<Field> fields, List<Method> methods) {
            this(comment, "private final", name, null, fields, null, methods);
        }
    }

    /** A field; {@code init} may be null. */
    record Field(String comment, String modifiers, String type, String name, Expr init) {
    }

    /** The constructor. */
    record Constructor(String modifiers, String name, List<Param> params, List<Stmt> body) {
    }

    /** A method; {@code comment} may be null. */
    record Method(String comment, boolean override, String modifiers, String result, String name, List<Param> params,
                  List<Stmt> body) {
    }

    /** A parameter. */
    record Param(String type, String name) {
    }

    // ---- statements ---------------------------------------------------------------------

    /** A statement. */
    sealed interface Stmt {
    }

    /** {@code type name = init;} */
    record Local(String type, String name, Expr init) implements Stmt {
    }

    /** {@code expr;} */
    record ExprStmt(Expr expr) implements Stmt {
    }

    /** {@code if (condition) { then } else { otherwise }}; {@code otherwise} may be null. */
    record If(Expr condition, List<Stmt> then, List<Stmt> otherwise) implements Stmt {
    }

    /** {@code while (condition) { body }}. */
    record While(Expr condition, List<Stmt> body) implements Stmt {
    }

    /** {@code for (long var = from, end = to; var <= end; var++) { body }}. */
    record CountedFor(String var, Expr from, String end, Expr to, List<Stmt> body) implements Stmt {
    }

    /** {@code for (type var : iterable) { body }}. */
    record Foreach(String type, String var, Expr iterable, List<Stmt> body) implements Stmt {
    }

    /** {@code return value;}; {@code value} may be null. */
    record Return(Expr value) implements Stmt {
    }

    /** {@code { body }}: scopes the temporaries of a read-modify-write. */
    record Block(List<Stmt> body) implements Stmt {
    }

    /**
     * {@code switch (selector) { case 0 -> cases[0]; ... }}, or {@code return switch ...} if
     * {@code returns}; any other value throws.
     */
    record Switch(Expr selector, List<Expr> cases, boolean returns) implements Stmt {
    }

    /** {@code // text}. */
    record Comment(String text) implements Stmt {
    }

    /**
     * {@code stmt}, which the StarL statement on source line {@code line} became: the emitter
     * notes that line for every Java line {@code stmt} takes (a statement nested in it that
     * is located itself has its own), so that the class files can tell StarL's lines.
     */
    record Located(int line, Stmt stmt) implements Stmt {
    }

    // ---- expressions --------------------------------------------------------------------

    /** An expression. */
    sealed interface Expr {
    }

    /** A literal or a name, printed as is. */
    record Atom(String text) implements Expr {
    }

    /** {@code target.name}. */
    record Select(Expr target, String name) implements Expr {
    }

    /** {@code target.name(args)}, or {@code name(args)} if {@code target} is null. */
    record Call(Expr target, String name, List<Expr> args, boolean argsOnLines) implements Expr {
        Call(Expr target, String name, List<Expr> args) {
            this(target, name, args, false);
        }
    }

    /** {@code new type(args)}. */
    record New(String type, List<Expr> args) implements Expr {
    }

    /** {@code left op right}. */
    record Binary(String op, Expr left, Expr right) implements Expr {
    }

    /** {@code op operand}. */
    record Unary(String op, Expr operand) implements Expr {
    }

    /** {@code (type) operand}. */
    record Cast(String type, Expr operand) implements Expr {
    }

    /** {@code target op value}, as an expression statement. */
    record Assign(Expr target, String op, Expr value) implements Expr {
    }

    /** {@code operand++} or {@code operand--}. */
    record Postfix(Expr operand, String op) implements Expr {
    }

    /** {@code target::name}. */
    record MethodRef(String target, String name) implements Expr {
    }
}
