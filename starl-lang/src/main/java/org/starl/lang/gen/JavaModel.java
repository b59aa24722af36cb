package org.starl.lang.gen;

import java.util.List;

/**
 * What to generate, apart from how it is spelled: a small typed model of the one Java class
 * a program becomes. The lowering ({@link Lowering}) builds it from the checked AST and
 * writes no Java text; {@link JavaEmitter} spells it. Names are Java names as
 * {@link JavaNames} chooses them; everything else (keywords, modifiers, types, operators,
 * literals, punctuation, comment escapes) is the emitter's.
 */
final class JavaModel {
    private JavaModel() {
    }

    /** The compilation unit; {@code staticImports} are the classes whose static members are all imported. */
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
     * {@code VALUES[i]} ({@link TableValue}).
     */
    record Enum(String comment, String name, List<String> constants, List<String> starlNames, Expr table) {
    }

    /**
     * An inner class of the program class: it sees the program's fields and methods.
     * {@code superclass} and {@code constructor} may be null.
     */
    record Nested(String comment, Modifiers modifiers, String name, String superclass, List<String> interfaces,
                  List<Field> fields, Constructor constructor, List<Method> methods) {
        Nested(String comment, String name, List<Field> fields, List<Method> methods) {
            this(comment, Modifiers.PRIVATE_FINAL, name, null, List.of(), fields, null, methods);
        }
    }

    /** The modifiers of a declaration. */
    enum Modifiers {
        /** None: package access. */
        NONE,
        FINAL,
        PRIVATE,
        PRIVATE_FINAL,
        PRIVATE_STATIC_FINAL,
        PUBLIC
    }

    /** A field; {@code comment} and {@code init} may be null. */
    record Field(String comment, Modifiers modifiers, TypeRef type, String name, Expr init) {
    }

    /** A constructor. */
    record Constructor(Modifiers modifiers, String name, List<Param> params, List<Stmt> body) {
    }

    /** A method; {@code comment} may be null. */
    record Method(String comment, boolean override, Modifiers modifiers, TypeRef result, String name,
                  List<Param> params, List<Stmt> body) {
    }

    /** A parameter. */
    record Param(TypeRef type, String name) {
    }

    // ---- types --------------------------------------------------------------------------

    /** A Java type. */
    sealed interface TypeRef {
    }

    /** A primitive type, or {@code void}. */
    enum Primitive implements TypeRef {
        LONG, DOUBLE, BOOLEAN, INT, VOID
    }

    /** A class type by its simple name, with its type arguments; {@code diamond} leaves them to javac ({@code new ArrayList<>()}). */
    record Named(String name, List<TypeRef> args, boolean diamond) implements TypeRef {
        Named(String name) {
            this(name, List.of(), false);
        }

        Named(String name, TypeRef arg) {
            this(name, List.of(arg), false);
        }

        static Named diamond(String name) {
            return new Named(name, List.of(), true);
        }
    }

    // ---- statements ---------------------------------------------------------------------

    /** A statement. */
    sealed interface Stmt {
    }

    /** {@code type name = init;} */
    record Local(TypeRef type, String name, Expr init) implements Stmt {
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
    record Foreach(TypeRef type, String var, Expr iterable, List<Stmt> body) implements Stmt {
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

    /** A line comment. */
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

    /** A literal. */
    sealed interface Literal extends Expr {
    }

    /** A {@code long} literal. */
    record LongLit(long value) implements Literal {
    }

    /** An {@code int} literal. */
    record IntLit(int value) implements Literal {
    }

    /** A {@code double} literal as StarL's source writes it (StarL's Float literals are Java's too). */
    record DoubleLit(String starlText) implements Literal {
    }

    /** A {@code double} literal of a whole number: an Int literal widened to a Float. */
    record WholeDoubleLit(long value) implements Literal {
    }

    /** A string literal of {@code value}. */
    record StringLit(String value) implements Literal {
    }

    /** {@code true} or {@code false}. */
    record BoolLit(boolean value) implements Literal {
    }

    /** {@code null}. */
    record NullLit() implements Literal {
    }

    /** A name: of a local, a field, a method's target or a type; qualified ({@code Obstacles.NONE}, {@code variables2.x_}) or simple. */
    record Name(String name) implements Expr {
    }

    /** {@code this}, or {@code Outer.this} if {@code outer} is not null. */
    record This(String outer) implements Expr {
    }

    /** {@code target.name}. */
    record Select(Expr target, String name) implements Expr {
    }

    /** {@code type.VALUES[index]}: a value of an enum written as a table. */
    record TableValue(String type, int index) implements Expr {
    }

    /** {@code target.name(args)}, or {@code name(args)} if {@code target} is null; {@code argsOnLines} puts each argument on a line. */
    record Call(Expr target, String name, List<Expr> args, boolean argsOnLines) implements Expr {
        Call(Expr target, String name, List<Expr> args) {
            this(target, name, args, false);
        }
    }

    /** {@code super(args)}, the call of the superclass's constructor. */
    record SuperCall(List<Expr> args) implements Expr {
    }

    /** {@code new type(args)}. */
    record New(TypeRef type, List<Expr> args) implements Expr {
    }

    /** The binary operators. */
    enum BinaryOp {
        OR, AND, EQUAL, NOT_EQUAL, LESS, LESS_EQUAL, GREATER, GREATER_EQUAL, ADD, SUBTRACT, MULTIPLY, DIVIDE,
        REMAINDER;

        /** True for a comparison or a logical operator, which compiles to a compare and jumps. */
        boolean jumps() {
            return switch (this) {
                case OR, AND, EQUAL, NOT_EQUAL, LESS, LESS_EQUAL, GREATER, GREATER_EQUAL -> true;
                default -> false;
            };
        }
    }

    /** {@code left op right}. */
    record Binary(BinaryOp op, Expr left, Expr right) implements Expr {
    }

    /** The unary operators. */
    enum UnaryOp {
        NEGATE, NOT
    }

    /** {@code op operand}. */
    record Unary(UnaryOp op, Expr operand) implements Expr {
    }

    /** {@code (type) operand}. */
    record Cast(TypeRef type, Expr operand) implements Expr {
    }

    /** {@code target = value}, or {@code target op= value} if {@code compound} is not null; as an expression statement. */
    record Assign(Expr target, BinaryOp compound, Expr value) implements Expr {
        Assign(Expr target, Expr value) {
            this(target, null, value);
        }
    }

    /** {@code operand++}, or {@code operand--} if not {@code increment}. */
    record Postfix(Expr operand, boolean increment) implements Expr {
    }

    /** {@code target::name}. */
    record MethodRef(Expr target, String name) implements Expr {
    }
}
