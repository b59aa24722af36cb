package org.starl.lang.check;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.starl.lang.ast.TypeRef;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.NearestName;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * Turns written types into {@link Type}s for the {@link Resolver}: type names are not
 * case-sensitive, a list is one level deep, and an enum may only be the type of a top-level
 * variable, each written enum its own type. Reports unknown types (with the type meant)
 * and types in places the language does not allow.
 */
final class TypeResolver {
    private static final Map<String, Type> BASIC_TYPES = Map.of(
            "int", Type.Basic.INT, "float", Type.Basic.FLOAT, "bool", Type.Basic.BOOL, "string", Type.Basic.STRING,
            "itemposition", Type.Basic.POSITION, "obstacles", Type.Basic.OBSTACLES);
    /** The types as a suggestion spells them. */
    private static final List<String> TYPE_NAMES = List.of("Int", "Float", "Bool", "String", "ItemPosition", "Obstacles");
    /** Other languages' names of the types, which no edit distance finds. */
    private static final Map<String, String> TYPE_ALIASES = Map.of(
            "integer", "Int", "long", "Int", "double", "Float", "real", "Float", "boolean", "Bool",
            "position", "ItemPosition", "point", "ItemPosition");

    private final Reporter reporter;
    private final List<Type.EnumType> enums = new ArrayList<>();

    TypeResolver(Reporter reporter) {
        this.reporter = reporter;
    }

    /** The enum types made so far, in declaration order. */
    List<Type.EnumType> enums() {
        return List.copyOf(enums);
    }

    /** The type of a top-level variable {@code owner}: a written enum is a new enum type. */
    Type topLevelType(TypeRef ref, String owner) {
        if (ref instanceof TypeRef.Enum written) {
            List<String> names = new ArrayList<>();
            Map<String, Span> seen = new HashMap<>();
            for (TypeRef.Constant constant : written.constants()) {
                Span before = seen.putIfAbsent(constant.name(), constant.span());
                if (before != null) {
                    reporter.report(DiagnosticCode.DUPLICATE, constant.span(), constant.name(), before.line());
                } else {
                    names.add(constant.name());
                }
            }
            Type.EnumType type = new Type.EnumType(owner, names);
            enums.add(type);
            return type;
        }
        return named((TypeRef.Named) ref);
    }

    /** The type of a shared variable: neither an enum nor Obstacles. */
    Type sharedType(TypeRef ref) {
        if (ref instanceof TypeRef.Enum) {
            reporter.report(DiagnosticCode.SHARED_TYPE, ref.span(), "an enum");
            return Type.Basic.ERROR;
        }
        Type type = named((TypeRef.Named) ref);
        Type element = type instanceof Type.ListOf list ? list.element() : type;
        if (element == Type.Basic.OBSTACLES) {
            reporter.report(DiagnosticCode.SHARED_TYPE, ref.span(), "Obstacles");
            return Type.Basic.ERROR;
        }
        return type;
    }

    /** The type of a local, a parameter or a result ({@code where}): no enum. */
    Type localType(TypeRef ref, String where) {
        if (ref instanceof TypeRef.Enum) {
            reporter.report(DiagnosticCode.ENUM_NOT_ALLOWED, ref.span(), where);
            return Type.Basic.ERROR;
        }
        return named((TypeRef.Named) ref);
    }

    private Type named(TypeRef.Named ref) {
        Type basic = BASIC_TYPES.get(ref.name().toLowerCase(Locale.ROOT));
        if (basic == null) {
            reporter.reportSuggesting(DiagnosticCode.UNKNOWN_TYPE, ref.span(), () -> nearestType(ref.name()), ref.name());
            return Type.Basic.ERROR;
        }
        if (ref.listDepth() > 1) {
            reporter.report(DiagnosticCode.NESTED_LIST, ref.span(), ref.name() + "[]".repeat(ref.listDepth()));
            return Type.Basic.ERROR;
        }
        return ref.listDepth() == 1 ? new Type.ListOf(basic) : basic;
    }

    /** The type {@code written} may have meant, whose names are not case-sensitive ({@code Integer} means Int). */
    private static String nearestType(String written) {
        String lower = written.toLowerCase(Locale.ROOT);
        String alias = TYPE_ALIASES.get(lower);
        if (alias != null) {
            return alias;
        }
        List<String> lowerNames = TYPE_NAMES.stream().map(name -> name.toLowerCase(Locale.ROOT)).toList();
        String nearest = NearestName.among(lower, lowerNames);
        return nearest == null ? null : TYPE_NAMES.get(lowerNames.indexOf(nearest));
    }
}
