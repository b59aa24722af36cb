package org.starl.lang.gen;

import java.util.HashSet;
import java.util.Locale;
import java.util.Set;

/**
 * Java names for StarL names. A StarL name is kept as it is unless Java reserves it or it
 * would clash with a name the generated class relies on ({@code ctx}, the imported types,
 * the statically imported built-ins); then it gets a trailing underscore, and a number if
 * that is taken too.
 */
final class JavaNames {
    static final Set<String> KEYWORDS = Set.of(
            "abstract", "assert", "boolean", "break", "byte", "case", "catch", "char", "class", "const", "continue",
            "default", "do", "double", "else", "enum", "extends", "final", "finally", "float", "for", "goto", "if",
            "implements", "import", "instanceof", "int", "interface", "long", "native", "new", "package", "private",
            "protected", "public", "return", "short", "static", "strictfp", "super", "switch", "synchronized", "this",
            "throw", "throws", "transient", "try", "void", "volatile", "while", "true", "false", "null", "var",
            "record", "yield", "sealed", "permits", "non-sealed", "_");

    /** Simple type names the generated code refers to. */
    static final Set<String> TYPES = Set.of(
            "ArrayList", "List", "AppContext", "Block", "StarlProgram", "ItemPosition", "Obstacles", "SwVariable",
            "MwVariable", "ValueType", "Builtins", "String", "Long", "Double", "Boolean", "Object", "Math", "Integer",
            "Override", "System", "Class", "Enum");

    /** Method names a program's functions and blocks may not take. */
    static final Set<String> METHODS = Set.of(
            "name", "blocks", "usesCoordination", "equals", "hashCode", "toString", "getClass", "wait", "notify", "notifyAll", "finalize",
            "clone", "dist", "planarDist", "ball", "column", "union", "point", "sqrt", "abs", "min", "max", "sin", "cos", "atan2", "floor", "ceil", "str", "at",
            "setAt", "removeAt", "div", "mod");

    private JavaNames() {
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

        /** A Java name for {@code wanted}, distinct from every name handed out before. */
        String claim(String wanted) {
            String base = KEYWORDS.contains(wanted) || reserved.contains(wanted) ? wanted + "_" : wanted;
            String candidate = base;
            for (int n = 2; taken.contains(candidate) || KEYWORDS.contains(candidate); n++) {
                candidate = base + n;
            }
            taken.add(candidate);
            return candidate;
        }

        /** Marks {@code name} as taken. */
        void take(String name) {
            taken.add(name);
        }
    }
}
