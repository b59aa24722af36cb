package org.starl.lang.check;

import java.util.List;
import org.starl.lang.ast.Item;

/** A function declared by the program: its parameters and result type. */
public record FunctionSymbol(Item.FunDecl decl, List<Symbol> params, Type result) {

    /** The function's name. */
    public String name() {
        return decl.name();
    }
}
