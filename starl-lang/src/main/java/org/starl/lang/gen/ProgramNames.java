package org.starl.lang.gen;

import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.starl.lang.check.FunctionSymbol;
import org.starl.lang.check.Symbol;

/**
 * The Java names of one program's things, as {@link JavaNames} chooses them: its class, its
 * nested types and generated methods (each from a space of its own, so that none clashes),
 * the field of each top-level variable, the method of each function and the locals of the
 * method being lowered.
 */
final class ProgramNames {
    private final String className;
    /** Names of the nested types: enums and the classes a large program is split into. */
    private final JavaNames.Space types;
    /** Names of the generated methods: guards, effects. */
    private final JavaNames.Space methods;
    private final Map<Symbol, String> fields = new IdentityHashMap<>();
    private final Map<FunctionSymbol, String> functions = new IdentityHashMap<>();
    private final LocalNames locals = new LocalNames();
    /** True while an effect whose locals are fields of its own class is lowered: fields of the program are then qualified. */
    private boolean qualifyFields;

    ProgramNames(String programName) {
        this.className = JavaNames.className(programName);
        Set<String> reservedTypes = new HashSet<>(JavaNames.TYPES);
        reservedTypes.add(className);
        this.types = new JavaNames.Space(reservedTypes);
        Set<String> reservedMethods = new HashSet<>(JavaNames.METHODS);
        reservedMethods.addAll(List.of("addTo", "run", "getAsBoolean"));
        this.methods = new JavaNames.Space(reservedMethods);
    }

    String className() {
        return className;
    }

    JavaNames.Space types() {
        return types;
    }

    JavaNames.Space methods() {
        return methods;
    }

    LocalNames locals() {
        return locals;
    }

    void nameField(Symbol variable, String field) {
        fields.put(variable, field);
    }

    void nameFunction(FunctionSymbol function, String method) {
        functions.put(function, method);
    }

    /** The field of a top-level variable (a holder's field is {@code variables2.x_}). */
    String field(Symbol variable) {
        return fields.get(variable);
    }

    /** The method of a function. */
    String function(FunctionSymbol function) {
        return functions.get(function);
    }

    /** The fields of all top-level variables. */
    Set<String> fieldNames() {
        return new HashSet<>(fields.values());
    }

    boolean qualifyFields() {
        return qualifyFields;
    }

    void qualifyFields(boolean qualify) {
        this.qualifyFields = qualify;
    }
}
