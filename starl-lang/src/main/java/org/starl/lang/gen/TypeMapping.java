package org.starl.lang.gen;

import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.starl.lang.check.Type;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.gen.JavaModel.Atom;
import org.starl.lang.gen.JavaModel.Call;

/**
 * StarL types as Java types, zero values and the runtime's {@code ValueType}s, and the
 * imports they need: Int, Float and Bool are primitives, a list is an {@code ArrayList} of
 * the boxed type (an unmodifiable {@code List} where the runtime hands one out), an enum is
 * the nested enum named for it.
 */
final class TypeMapping {
    private final Set<String> imports = new TreeSet<>();
    private final Map<Type.EnumType, String> enumNames = new IdentityHashMap<>();
    /** Per enum type, its constants' Java names (a Java enum) or their indexes (a table) by StarL name. */
    private final Map<Type.EnumType, Map<String, String>> enumConstants = new IdentityHashMap<>();

    /**
     * Records the Java name of an enum type and of its constants; {@code javaConstants} is
     * null for an enum written as a table, whose constants are {@code VALUES[i]}.
     */
    void nameEnum(Type.EnumType type, String name, List<String> javaConstants) {
        enumNames.put(type, name);
        Map<String, String> constants = new HashMap<>();
        for (int i = 0; i < type.constants().size(); i++) {
            constants.put(type.constants().get(i), javaConstants == null ? "VALUES[" + i + "]" : javaConstants.get(i));
        }
        enumConstants.put(type, constants);
    }

    /** The Java expression of an enum constant. */
    JavaModel.Expr enumConstant(Type.EnumType type, String constant) {
        return new JavaModel.Select(new Atom(enumNames.get(type)), enumConstants.get(type).get(constant));
    }

    /** The Java name of an enum type. */
    String enumName(Type.EnumType type) {
        return enumNames.get(type);
    }

    /** Adds an import. */
    void require(String qualified) {
        imports.add(qualified);
    }

    /** The imports so far, in order. */
    List<String> imports() {
        return List.copyOf(imports);
    }

    String javaType(Type type) {
        if (type instanceof Type.ListOf list) {
            imports.add("java.util.ArrayList");
            return "ArrayList<" + boxedType(list.element()) + ">";
        }
        if (type instanceof Type.EnumType enumType) {
            return enumNames.get(enumType);
        }
        return switch ((Basic) type) {
            case INT -> "long";
            case FLOAT -> "double";
            case BOOL -> "boolean";
            case STRING -> "String";
            case POSITION -> use("ItemPosition", "org.starl.runtime.geom.ItemPosition");
            case OBSTACLES -> use("Obstacles", "org.starl.runtime.geom.Obstacles");
            case VOID -> "void";
            case ERROR -> "Object";
        };
    }

    String boxedType(Type type) {
        if (type instanceof Type.ListOf list) {
            return "List<" + boxedType(list.element()) + ">";
        }
        return switch ((Basic) type) {
            case INT -> "Long";
            case FLOAT -> "Double";
            case BOOL -> "Boolean";
            default -> javaType(type);
        };
    }

    String use(String simpleName, String qualified) {
        imports.add(qualified);
        return simpleName;
    }

    JavaModel.Expr zero(Type type) {
        if (type instanceof Type.ListOf) {
            javaType(type);
            return new JavaModel.New("ArrayList<>", List.of());
        }
        if (type instanceof Type.EnumType enumType) {
            return enumConstant(enumType, enumType.constants().get(0));
        }
        return switch ((Basic) type) {
            case INT -> new Atom("0L");
            case FLOAT -> new Atom("0.0");
            case BOOL -> new Atom("false");
            case STRING -> new Atom("\"\"");
            case POSITION -> new JavaModel.Select(new Atom(javaType(type)), "ORIGIN");
            case OBSTACLES -> new JavaModel.Select(new Atom(javaType(type)), "NONE");
            default -> new Atom("null");
        };
    }

    JavaModel.Expr valueType(Type type) {
        use("ValueType", "org.starl.runtime.dsm.ValueType");
        if (type instanceof Type.ListOf list) {
            return new Call(new Atom("ValueType"), "listOf", List.of(valueType(list.element())));
        }
        String constant = switch ((Basic) type) {
            case INT -> "INT";
            case FLOAT -> "FLOAT";
            case BOOL -> "BOOL";
            case STRING -> "STRING";
            default -> "POSITION";
        };
        return new JavaModel.Select(new Atom("ValueType"), constant);
    }

    JavaModel.Expr sharedZero(Type type) {
        if (type instanceof Type.ListOf) {
            require("org.starl.runtime.util.Lists");
            return new Call(new Atom("Lists"), "of", List.of());
        }
        return zero(type);
    }
}
