package org.starl.lang.gen;

import java.util.HashSet;
import java.util.Locale;
import java.util.Set;

/**
 * Java names for StarL names, chosen so that no name a program picks can clash with a name
 * the generated code or the runtime uses, whatever the program calls its things:
 * <ul>
 *   <li>every StarL variable, shared variable, function, parameter and local is its StarL
 *       name with a trailing underscore ({@code x} is {@code x_}, {@code class} is
 *       {@code class_}); a local that must differ from a local of the same name in scope
 *       gets a number after the underscore ({@code x_2}). So a user name always has an
 *       underscore followed by nothing or by digits at its end;</li>
 *   <li>every name the generator makes up (block methods such as {@code moveGuard}, the
 *       methods and classes a large program is split into, temporaries such as
 *       {@code index}) ends in a letter or in digits after a letter, and type names (the
 *       program class, enum types, nested classes) have no underscore at all; the runtime's
 *       and Java's own names ({@code ctx}, {@code List}, {@code Block}, {@code str},
 *       {@code toString}, ...) end in a letter too.</li>
 * </ul>
 * The run-time names stay the StarL names: blocks, shared variables, enum constants and the
 * variables the simulator's viewer shows are all given or printed under their StarL names.
 */
final class JavaNames {
    static final Set<String> KEYWORDS = Set.of(
            "abstract", "assert", "boolean", "break", "byte", "case", "catch", "char", "class", "const", "continue",
            "default", "do", "double", "else", "enum", "extends", "final", "finally", "float", "for", "goto", "if",
            "implements", "import", "instanceof", "int", "interface", "long", "native", "new", "package", "private",
            "protected", "public", "return", "short", "static", "strictfp", "super", "switch", "synchronized", "this",
            "throw", "throws", "transient", "try", "void", "volatile", "while", "true", "false", "null", "var",
            "record", "yield", "sealed", "permits", "non-sealed", "_");

    /** Simple type names the generated code refers to: no type the generator names may take them. */
    static final Set<String> TYPES = Set.of(
            "ArrayList", "List", "Lists", "AppContext", "Block", "StarlProgram", "ItemPosition", "Obstacles",
            "SwVariable", "MwVariable", "ValueType", "Builtins", "String", "Long", "Double", "Boolean", "Object",
            "Math", "Integer", "Override", "System", "Class", "Enum", "Runnable", "BooleanSupplier",
            "IllegalStateException");

    /** Method names no generated method may take: the inherited ones and the statically imported built-ins. */
    static final Set<String> METHODS = Set.of(
            "name", "blocks", "usesCoordination", "equals", "hashCode", "toString", "getClass", "wait", "notify",
            "notifyAll", "finalize", "clone", "dist", "planarDist", "ball", "column", "union", "point", "sqrt", "abs",
            "min", "max", "sin", "cos", "atan2", "floor", "ceil", "str", "at", "setAt", "removeAt", "div", "mod");

    private JavaNames() {
    }

    /** The Java name of a StarL variable, function, parameter or local: {@code x} becomes {@code x_}. */
    static String user(String starlName) {
        return starlName + "_";
    }

    /** The class name for a program: {@code waypoint-race} becomes {@code WaypointRace}. */
    static String className(String programName) {
        StringBuilder name = new StringBuilder();
        boolean upper = true;
        for (char c : programName.toCharArray()) {
            if (Character.isLetterOrDigit(c) && c < 128) {
                name.append(upper ? Character.toUpperCase(c) : c);
                upper = false;
            } else {
                upper = true;
            }
        }
        if (name.length() == 0 || !Character.isLetter(name.charAt(0))) {
            name.insert(0, "Program");
        }
        String result = name.toString();
        return TYPES.contains(result) ? result + "Program" : result;
    }

    /**
     * A type name made from a StarL name: capitalised, its underscores dropped ({@code my_mode}
     * becomes {@code MyMode}), so that no variable's Java name can obscure it.
     */
    static String typeName(String starlName) {
        StringBuilder name = new StringBuilder();
        boolean upper = true;
        for (char c : starlName.toCharArray()) {
            if (c == '_') {
                upper = true;
            } else {
                name.append(upper ? Character.toUpperCase(c) : c);
                upper = false;
            }
        }
        if (name.length() == 0 || !Character.isLetter(name.charAt(0))) {
            name.insert(0, "E");
        }
        return name.toString();
    }

    /** {@code loc} becomes {@code Loc}. */
    static String capitalised(String name) {
        return name.substring(0, 1).toUpperCase(Locale.ROOT) + name.substring(1);
    }

    /** One name space of the generated class: hands out distinct Java names. */
    static final class Space {
        private final Set<String> taken = new HashSet<>();
        private final Set<String> reserved;

        Space(Set<String> reserved) {
            this.reserved = reserved;
        }

        /** A Java name for {@code wanted}, distinct from every reserved name and every name handed out before. */
        String claim(String wanted) {
            String base = KEYWORDS.contains(wanted) ? wanted + "_" : wanted;
            String candidate = base;
            for (int n = 2; taken.contains(candidate) || reserved.contains(candidate) || KEYWORDS.contains(candidate);
                    n++) {
                candidate = base + n;
            }
            taken.add(candidate);
            return candidate;
        }
    }
}
