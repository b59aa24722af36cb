package org.starl.lang.gen;

import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.starl.lang.check.Type;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.gen.JavaModel.Call;
import org.starl.lang.gen.JavaModel.Name;
import org.starl.lang.gen.JavaModel.Named;
import org.starl.lang.gen.JavaModel.Primitive;

/**
 * StarL types as Java types, zero values and the runtime's {@code ValueType}s, and the
 * imports they need: Int, Float and Bool are primitives, a list is an {@code ArrayList} of
 * the boxed type (an unmodifiable {@code List} where the runtime hands one out), an enum is
 * the nested enum named for it.
 */
final class TypeMapping {
    private final Set<String> imports = new TreeSet<>();
    private final Map<Type.EnumType, String> enumNames = new IdentityHashMap<>();
    /** Per enum type, its constants' Java expressions by StarL name. */
    private final Map<Type.EnumType, Map<String, JavaModel.Expr>> enumConstants = new IdentityHashMap<>();

    /**
     * Records the Java name of an enum type and of its constants; {@code javaConstants} is
     * null for an enum written as a table, whose constants are {@code VALUES[i]}.
     */
    void nameEnum(Type.EnumType type, String name, List<String> javaConstants) {
        enumNames.put(type, name);
        Map<String, JavaModel.Expr> constants = new HashMap<>();
        for (int i = 0; i < type.constants().size(); i++) {
            constants.put(type.constants().get(i), javaConstants == null ? new JavaModel.TableValue(name, i)
                    : new JavaModel.Select(new Name(name), javaConstants.get(i)));
        }
        enumConstants.put(type, constants);
    }

    /** The Java expression of an enum constant. */
    JavaModel.Expr enumConstant(Type.EnumType type, String constant) {
        return enumConstants.get(type).get(constant);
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

    /** The Java type of a StarL variable of {@code type}. */
    JavaModel.TypeRef javaType(Type type) {
        if (type instanceof Type.ListOf list) {
            imports.add("java.util.ArrayList");
            return new Named("ArrayList", boxedType(list.element()));
        }
        if (type instanceof Type.EnumType enumType) {
            return new Named(enumNames.get(enumType));
        }
        return switch ((Basic) type) {
            case INT -> Primitive.LONG;
            case FLOAT -> Primitive.DOUBLE;
            case BOOL -> Primitive.BOOLEAN;
            case STRING -> new Named("String");
            case POSITION -> new Named(use("ItemPosition", "org.starl.runtime.geom.ItemPosition"));
            case OBSTACLES -> new Named(use("Obstacles", "org.starl.runtime.geom.Obstacles"));
            case VOID -> Primitive.VOID;
            case ERROR -> new Named("Object");
        };
    }

    /** The Java type of a value of {@code type} where Java needs an object: a list's element, a shared value. */
    JavaModel.TypeRef boxedType(Type type) {
        if (type instanceof Type.ListOf list) {
            return new Named("List", boxedType(list.element()));
        }
        return switch ((Basic) type) {
            case INT -> new Named("Long");
            case FLOAT -> new Named("Double");
            case BOOL -> new Named("Boolean");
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
            return new JavaModel.New(Named.diamond("ArrayList"), List.of());
        }
        if (type instanceof Type.EnumType enumType) {
            return enumConstant(enumType, enumType.constants().get(0));
        }
        return switch ((Basic) type) {
            case INT -> new JavaModel.LongLit(0);
            case FLOAT -> new JavaModel.WholeDoubleLit(0);
            case BOOL -> new JavaModel.BoolLit(false);
            case STRING -> new JavaModel.StringLit("");
            case POSITION -> new JavaModel.Select(new Name(use("ItemPosition", "org.starl.runtime.geom.ItemPosition")), "ORIGIN");
            case OBSTACLES -> new JavaModel.Select(new Name(use("Obstacles", "org.starl.runtime.geom.Obstacles")), "NONE");
            default -> new JavaModel.NullLit();
        };
    }

    JavaModel.Expr valueType(Type type) {
        use("ValueType", "org.starl.runtime.dsm.ValueType");
        if (type instanceof Type.ListOf list) {
            return new Call(new Name("ValueType"), "listOf", List.of(valueType(list.element())));
        }
        String constant = switch ((Basic) type) {
            case INT -> "INT";
            case FLOAT -> "FLOAT";
            case BOOL -> "BOOL";
            case STRING -> "STRING";
            default -> "POSITION";
        };
        return new JavaModel.Select(new Name("ValueType"), constant);
    }

    JavaModel.Expr sharedZero(Type type) {
        if (type instanceof Type.ListOf) {
            require("org.starl.runtime.util.Lists");
            return new Call(new Name("Lists"), "of", List.of());
        }
        return zero(type);
    }
}
