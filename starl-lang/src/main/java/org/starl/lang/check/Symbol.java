package org.starl.lang.check;

import org.starl.lang.diag.Span;

/**
 * A named value of a program: a variable, a shared variable, an enum constant, a parameter
 * or a control flag. Symbols are compared by identity: two locals may share a name.
 */
public final class Symbol {

    /** What kind of value a symbol names. */
    public enum Kind {
        GLOBAL("a variable"), SHARED_SW("a sharedsw variable"), SHARED_MW("a sharedmw variable"),
        LOCAL("a local variable"), PARAM("a parameter"), ENUM_CONSTANT("an enum constant"), FLAG("a control flag");

        private final String description;

        Kind(String description) {
            this.description = description;
        }

        /** In words, with the article: {@code a variable}. */
        public String description() {
            return description;
        }
    }

    private final Kind kind;
    private final String name;
    private final Span span;
    private Type type;
    private final boolean selfId;

    Symbol(Kind kind, String name, Span span, Type type, boolean selfId) {
        this.kind = kind;
        this.name = name;
        this.span = span;
        this.type = type;
        this.selfId = selfId;
    }

    /** The kind. */
    public Kind kind() {
        return kind;
    }

    /** The name as written. */
    public String name() {
        return name;
    }

    /** Where it is declared; null for the built-in flags. */
    public Span span() {
        return span;
    }

    /** Its type; for a sharedsw variable, the type of one slot. */
    public Type type() {
        return type;
    }

    /** Sets the type of a symbol whose type is known only once the checker has run (a foreach variable). */
    void setType(Type type) {
        this.type = type;
    }

    /** True for a variable initialised with {@code getId()}: the robot's own id, if never assigned. */
    boolean initialisedWithId() {
        return selfId;
    }

    /** True for the top-level kinds: globals, shared variables, enum constants. */
    public boolean isTopLevel() {
        return kind == Kind.GLOBAL || kind == Kind.SHARED_SW || kind == Kind.SHARED_MW || kind == Kind.ENUM_CONSTANT;
    }

    @Override
    public String toString() {
        return kind + " " + name + ": " + type;
    }
}
