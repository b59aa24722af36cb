package org.starl.lang.ast;

import java.util.List;
import org.starl.lang.diag.Span;

/** A top-level item: a declaration, a shared variable, a function or a guarded-command block. */
public sealed interface Item {

    /** Where the item's name is. */
    Span span();

    /** The item's name. */
    String name();

    /** {@code name: Type [= init]}, at the top level or among statements; {@code init} may be null. */
    record VarDecl(Span span, String name, TypeRef type, Expr init) implements Item, Stmt {
    }

    /** {@code sharedsw name[index]: Type [= init]} or {@code sharedmw name: Type [= init]}. */
    record SharedDecl(Span span, boolean singleWriter, String name, String index, Span indexSpan,
                      TypeRef type, Expr init) implements Item, Stmt {
    }

    /** {@code fun name(params): Result ... end}; {@code result} is null for none. */
    record FunDecl(Span span, String name, List<Param> params, TypeRef result, List<Stmt> body) implements Item {
        /** Copies the lists. */
        public FunDecl {
            params = List.copyOf(params);
            body = List.copyOf(body);
        }
    }

    /** A parameter {@code name: Type}. */
    record Param(Span span, String name, TypeRef type) {
    }

    /** {@code [atomic] name() pre guard eff effect}. */
    record BlockDecl(Span span, boolean atomic, String name, Expr guard, List<Stmt> effect) implements Item {
        /** Copies the list. */
        public BlockDecl {
            effect = List.copyOf(effect);
        }
    }
}
