package org.starl.lang.gen;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.starl.lang.check.Symbol;

/**
 * The Java names of one method's locals. Java forbids a local that hides another local in
 * scope, so every name handed out (for a StarL local or a temporary) differs from those
 * live at that point; siblings may reuse names. A StarL local is named as
 * {@link JavaNames#user} says ({@code x_}, or {@code x_2} beside a live {@code x_}); a
 * temporary keeps the plain name it asks for ({@code index}, {@code copy}), which no StarL
 * name can become.
 */
final class LocalNames {
    private final Map<Symbol, String> names = new IdentityHashMap<>();
    private final Deque<List<String>> scopes = new ArrayDeque<>();
    private final Set<String> live = new HashSet<>();
    private final List<Symbol> declared = new ArrayList<>();
    private boolean distinct;

    /** Starts a method: no local is in scope. */
    void begin() {
        begin(false);
    }

    /**
     * Starts a method; if {@code distinct}, no two locals share a name, not even siblings
     * (their names stay taken when their scope ends), so that all can be fields of one class.
     */
    void begin(boolean distinct) {
        this.distinct = distinct;
        names.clear();
        scopes.clear();
        live.clear();
        declared.clear();
        push();
    }

    void push() {
        scopes.push(new ArrayList<>());
    }

    void pop() {
        List<String> scope = scopes.pop();
        if (!distinct) {
            live.removeAll(scope);
        }
    }

    /** A fresh name like {@code wanted}, in scope until the current scope is popped. */
    String claim(String wanted) {
        String candidate = wanted;
        for (int n = 2; live.contains(candidate); n++) {
            candidate = wanted + n;
        }
        live.add(candidate);
        scopes.peek().add(candidate);
        return candidate;
    }

    /** Claims the Java name of a StarL local or parameter. */
    String declare(Symbol symbol) {
        String name = claim(JavaNames.user(symbol.name()));
        names.put(symbol, name);
        declared.add(symbol);
        return name;
    }

    /** The StarL locals and parameters declared since {@link #begin}, in order. */
    List<Symbol> declared() {
        return List.copyOf(declared);
    }

    /** The Java name of a local declared in this method, or null for anything else. */
    String nameOf(Symbol symbol) {
        return names.get(symbol);
    }

    /** True if a local of this name is in scope (a field of the name must then be qualified). */
    boolean isLive(String name) {
        return live.contains(name);
    }
}
