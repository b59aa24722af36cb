package org.starl.lang.syntax;

import java.util.ArrayList;
import java.util.List;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.tree.ParseTree;
import org.antlr.v4.runtime.tree.TerminalNode;
import org.starl.lang.ast.Expr;
import org.starl.lang.ast.Item;
import org.starl.lang.ast.Program;
import org.starl.lang.ast.Stmt;
import org.starl.lang.ast.TypeRef;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.Reporter;
import org.starl.lang.diag.Span;

/**
 * Builds the AST from a parse tree without syntax errors. Reports what the grammar lets
 * through but the language does not: unknown escapes, literals out of range, and what goes
 * beyond the {@link Limits}: nesting, string length and parameter count. It is one concept,
 * the one walk from parse tree to AST (a method a grammar rule, sharing the nesting depths
 * the limits are counted in), and is kept whole.
 */
final class AstBuilder {
    private static final String MAX_LONG_PLUS_ONE = "9223372036854775808";

    private final Reporter reporter;
    /** How many constructs enclose the expression being built; 0 for a statement's own expressions. */
    private int expressionDepth;
    /** How many statements enclose the statement being built, as Java will nest them. */
    private int statementDepth;
    private boolean reportedTooDeep;

    AstBuilder(Reporter reporter) {
        this.reporter = reporter;
    }

    Program program(StarlParser.ProgramContext ctx) {
        List<Item> items = new ArrayList<>();
        for (StarlParser.ItemContext item : ctx.item()) {
            reportedTooDeep = false;
            items.add(item(item));
        }
        return new Program(items);
    }

    private Item item(StarlParser.ItemContext ctx) {
        if (ctx.declaration() != null) {
            return declaration(ctx.declaration());
        }
        if (ctx.sharedDecl() != null) {
            return shared(ctx.sharedDecl());
        }
        if (ctx.funDecl() != null) {
            return function(ctx.funDecl());
        }
        return block(ctx.blockDecl());
    }

    private Item.VarDecl declaration(StarlParser.DeclarationContext ctx) {
        return new Item.VarDecl(span(ctx.name), ctx.name.getText(), type(ctx.type()),
                ctx.expr() == null ? null : expr(ctx.expr()));
    }

    private Item.SharedDecl shared(StarlParser.SharedDeclContext ctx) {
        boolean sw = ctx.kind.getType() == StarlLexer.SHAREDSW;
        String index = ctx.index == null ? (ctx.LBRACK() != null ? "" : null) : ctx.index.getText();
        Span indexSpan = ctx.index != null ? span(ctx.index) : ctx.LBRACK() != null ? span(ctx.LBRACK().getSymbol()) : null;
        return new Item.SharedDecl(span(ctx.name), sw, ctx.name.getText(), index, indexSpan, type(ctx.type()),
                ctx.expr() == null ? null : expr(ctx.expr()));
    }

    private Item.FunDecl function(StarlParser.FunDeclContext ctx) {
        List<Item.Param> params = new ArrayList<>();
        for (StarlParser.ParamContext param : ctx.param()) {
            params.add(new Item.Param(span(param.name), param.name.getText(), type(param.type())));
        }
        if (params.size() > Limits.MAX_PARAMETERS) {
            reporter.report(DiagnosticCode.TOO_MANY_PARAMETERS, params.get(Limits.MAX_PARAMETERS).span(),
                    ctx.name.getText(), params.size(), Limits.MAX_PARAMETERS);
        }
        return new Item.FunDecl(span(ctx.name), ctx.name.getText(), params,
                ctx.type() == null ? null : type(ctx.type()), statements(ctx.body()));
    }

    private Item.BlockDecl block(StarlParser.BlockDeclContext ctx) {
        List<Stmt> effect = new ArrayList<>();
        for (StarlParser.StmtContext stmt : ctx.effect().stmt()) {
            effect.add(stmt(stmt));
        }
        return new Item.BlockDecl(span(ctx.name), ctx.ATOMIC() != null, ctx.name.getText(), expr(ctx.expr()), effect);
    }

    private TypeRef type(StarlParser.TypeContext ctx) {
        if (ctx.ENUM() != null) {
            List<TypeRef.Constant> constants = new ArrayList<>();
            for (TerminalNode id : ctx.ID()) {
                constants.add(new TypeRef.Constant(span(id.getSymbol()), id.getText()));
            }
            return new TypeRef.Enum(span(ctx.ENUM().getSymbol()), constants);
        }
        return new TypeRef.Named(span(ctx.name), ctx.name.getText(), ctx.LBRACK().size());
    }

    // ---- statements ---------------------------------------------------------------------

    /** The statements of a compound statement: one level deeper than it. */
    private List<Stmt> body(StarlParser.BodyContext ctx) {
        statementDepth++;
        try {
            return statements(ctx);
        } finally {
            statementDepth--;
        }
    }

    /** Statements on the current level: a function's, or those of a body. */
    private List<Stmt> statements(StarlParser.BodyContext ctx) {
        List<Stmt> stmts = new ArrayList<>(ctx.stmt().size());
        for (StarlParser.StmtContext stmt : ctx.stmt()) {
            stmts.add(stmt(stmt));
        }
        return stmts;
    }

    private Stmt stmt(StarlParser.StmtContext ctx) {
        if (statementDepth > Limits.MAX_STATEMENT_DEPTH) {
            return tooDeepStatement(ctx.getStart());
        }
        return nested(ctx);
    }

    /** Reports a statement nested too deep, and stands in for it. */
    private Stmt tooDeepStatement(Token at) {
        tooDeep(at, "statement", Limits.MAX_STATEMENT_DEPTH);
        return new Stmt.ExprStmt(span(at), new Expr.IntLit(span(at), 0));
    }

    private void tooDeep(Token at, String what, int limit) {
        if (!reportedTooDeep) {
            reportedTooDeep = true;
            reporter.report(DiagnosticCode.TOO_DEEP, span(at), what, limit);
        }
    }

    private Stmt nested(StarlParser.StmtContext ctx) {
        switch (ctx.getStart().getType()) {
            case StarlLexer.IF -> {
                return ifStmt(ctx.ifStmt());
            }
            case StarlLexer.FOR, StarlLexer.FOREACH, StarlLexer.WHILE -> {
                return loop(ctx);
            }
            default -> {
                return simple(ctx.simple());
            }
        }
    }

    private Stmt loop(StarlParser.StmtContext ctx) {
        if (ctx.FOR() != null) {
            return new Stmt.For(span(ctx.FOR().getSymbol()), ctx.var.getText(), span(ctx.var),
                    expr(ctx.expr(0)), expr(ctx.expr(1)), body(ctx.body()));
        }
        if (ctx.FOREACH() != null) {
            return new Stmt.Foreach(span(ctx.FOREACH().getSymbol()), ctx.var.getText(), span(ctx.var),
                    expr(ctx.expr(0)), body(ctx.body()));
        }
        return new Stmt.While(span(ctx.WHILE().getSymbol()), expr(ctx.expr(0)), body(ctx.body()));
    }

    private Stmt.If ifStmt(StarlParser.IfStmtContext ctx) {
        List<Stmt.Branch> branches = new ArrayList<>();
        Span span = span(ctx.IF().getSymbol());
        if (ctx.body() != null) {
            branches.add(new Stmt.Branch(expr(ctx.expr()), body(ctx.body())));
            int depth = statementDepth;
            try {
                // Java nests each 'elseif' in the 'else' of the branch before it.
                for (StarlParser.ElseIfPartContext part : ctx.elseIfPart()) {
                    statementDepth++;
                    if (statementDepth > Limits.MAX_STATEMENT_DEPTH) {
                        tooDeep(part.ELSEIF().getSymbol(), "'elseif'", Limits.MAX_STATEMENT_DEPTH);
                        break;
                    }
                    branches.add(new Stmt.Branch(expr(part.expr()), body(part.body())));
                }
                List<Stmt> otherwise = ctx.elsePart() == null ? null : body(ctx.elsePart().body());
                return new Stmt.If(span, branches, otherwise);
            } finally {
                statementDepth = depth;
            }
        }
        branches.add(new Stmt.Branch(expr(ctx.expr()), inline(ctx.inline(0))));
        return new Stmt.If(span, branches, ctx.inline().size() > 1 ? inline(ctx.inline(1)) : null);
    }

    /** The statements of a one-line 'if' or its 'else': one level deeper than the 'if'. */
    private List<Stmt> inline(StarlParser.InlineContext ctx) {
        List<Stmt> stmts = new ArrayList<>();
        statementDepth++;
        try {
            for (StarlParser.InlineStmtContext stmt : ctx.inlineStmt()) {
                if (statementDepth > Limits.MAX_STATEMENT_DEPTH) {
                    stmts.add(tooDeepStatement(stmt.getStart()));
                } else {
                    stmts.add(stmt.ifStmt() != null ? ifStmt(stmt.ifStmt()) : simple(stmt.simple()));
                }
            }
        } finally {
            statementDepth--;
        }
        return stmts;
    }

    private Stmt simple(StarlParser.SimpleContext ctx) {
        ParseTree first = ctx.getChild(0);
        if (first instanceof StarlParser.DeclarationContext decl) {
            return declaration(decl);
        }
        if (first instanceof StarlParser.SharedDeclContext decl) {
            return shared(decl);
        }
        if (first instanceof TerminalNode ret) {
            return new Stmt.Return(span(ret.getSymbol()),
                    ctx.getChildCount() > 1 ? expr((StarlParser.ExprContext) ctx.getChild(1)) : null);
        }
        Expr target = expr((StarlParser.ExprContext) first);
        if (ctx.op == null) {
            return new Stmt.ExprStmt(target.span(), target);
        }
        Span op = span(ctx.op);
        return switch (ctx.op.getType()) {
            case StarlLexer.INC -> new Stmt.Step(op, target, true);
            case StarlLexer.DEC -> new Stmt.Step(op, target, false);
            case StarlLexer.PLUS_ASSIGN -> new Stmt.Assign(op, target, Stmt.AssignOp.ADD, expr((StarlParser.ExprContext) ctx.getChild(2)));
            case StarlLexer.MINUS_ASSIGN -> new Stmt.Assign(op, target, Stmt.AssignOp.SUBTRACT, expr((StarlParser.ExprContext) ctx.getChild(2)));
            case StarlLexer.STAR_ASSIGN -> new Stmt.Assign(op, target, Stmt.AssignOp.MULTIPLY, expr((StarlParser.ExprContext) ctx.getChild(2)));
            case StarlLexer.SLASH_ASSIGN -> new Stmt.Assign(op, target, Stmt.AssignOp.DIVIDE, expr((StarlParser.ExprContext) ctx.getChild(2)));
            default -> new Stmt.Assign(op, target, Stmt.AssignOp.ASSIGN, expr((StarlParser.ExprContext) ctx.getChild(2)));
        };
    }

    // ---- expressions --------------------------------------------------------------------

    /** An operand of the construct being built: one level deeper than it. */
    private Expr operand(StarlParser.ExprContext ctx) {
        if (expressionDepth >= Limits.MAX_EXPRESSION_DEPTH) {
            tooDeep(ctx.getStart(), "expression", Limits.MAX_EXPRESSION_DEPTH);
            return new Expr.IntLit(span(ctx.getStart()), 0);
        }
        expressionDepth++;
        try {
            return expr(ctx);
        } finally {
            expressionDepth--;
        }
    }

    private Expr expr(StarlParser.ExprContext ctx) {
        if (ctx instanceof StarlParser.AtomContext atom) {
            return primary(atom.primary());
        }
        if (ctx instanceof StarlParser.MemberContext member) {
            Expr target = operand(member.expr());
            if (member.LPAREN() != null) {
                return new Expr.MethodCall(span(member.name), target, member.name.getText(), args(member.args()));
            }
            return new Expr.Field(span(member.name), target, member.name.getText());
        }
        if (ctx instanceof StarlParser.IndexContext index) {
            return new Expr.Index(span(index.LBRACK().getSymbol()), operand(index.expr(0)), operand(index.expr(1)));
        }
        if (ctx instanceof StarlParser.PrefixContext prefix) {
            return prefix(prefix);
        }
        return binary(ctx);
    }

    private Expr prefix(StarlParser.PrefixContext ctx) {
        Expr.UnaryOp op = ctx.op.getType() == StarlLexer.MINUS ? Expr.UnaryOp.NEGATE : Expr.UnaryOp.NOT;
        // -9223372036854775808 is an Int although 9223372036854775808 alone is not.
        if (op == Expr.UnaryOp.NEGATE && ctx.expr() instanceof StarlParser.AtomContext atom
                && atom.primary().INT_LIT() != null
                && withoutLeadingZeros(atom.primary().INT_LIT().getText()).equals(MAX_LONG_PLUS_ONE)) {
            return new Expr.IntLit(span(ctx.op), Long.MIN_VALUE);
        }
        return new Expr.Unary(span(ctx.op), op, operand(ctx.expr()));
    }

    private Expr binary(StarlParser.ExprContext ctx) {
        // Every binary alternative is 'expr op expr'.
        Token op = ((TerminalNode) ctx.getChild(1)).getSymbol();
        StarlParser.ExprContext left = (StarlParser.ExprContext) ctx.getChild(0);
        StarlParser.ExprContext right = (StarlParser.ExprContext) ctx.getChild(2);
        Expr.BinaryOp kind = switch (op.getType()) {
            case StarlLexer.STAR -> Expr.BinaryOp.MULTIPLY;
            case StarlLexer.SLASH -> Expr.BinaryOp.DIVIDE;
            case StarlLexer.PERCENT -> Expr.BinaryOp.REMAINDER;
            case StarlLexer.PLUS -> Expr.BinaryOp.ADD;
            case StarlLexer.MINUS -> Expr.BinaryOp.SUBTRACT;
            case StarlLexer.LT -> Expr.BinaryOp.LESS;
            case StarlLexer.LE -> Expr.BinaryOp.LESS_EQUAL;
            case StarlLexer.GT -> Expr.BinaryOp.GREATER;
            case StarlLexer.GE -> Expr.BinaryOp.GREATER_EQUAL;
            case StarlLexer.EQ -> Expr.BinaryOp.EQUAL;
            case StarlLexer.NE -> Expr.BinaryOp.NOT_EQUAL;
            case StarlLexer.ANDAND, StarlLexer.AND -> Expr.BinaryOp.AND;
            default -> Expr.BinaryOp.OR;
        };
        return new Expr.Binary(span(op), kind, operand(left), operand(right));
    }

    private Expr primary(StarlParser.PrimaryContext ctx) {
        // Dispatch on the first token: the generated accessors each scan the children.
        Token first = ctx.getStart();
        switch (first.getType()) {
            case StarlLexer.INT_LIT -> {
                return intLiteral(first);
            }
            case StarlLexer.FLOAT_LIT -> {
                return floatLiteral(first);
            }
            case StarlLexer.STRING_LIT -> {
                return stringLiteral(first);
            }
            case StarlLexer.TRUE -> {
                return new Expr.BoolLit(span(first), true);
            }
            case StarlLexer.FALSE -> {
                return new Expr.BoolLit(span(first), false);
            }
            case StarlLexer.ID -> {
                if (ctx.getChildCount() > 1) {
                    return new Expr.Call(span(first), first.getText(), args(ctx.args()));
                }
                return new Expr.Name(span(first), first.getText());
            }
            default -> {
                return operand(ctx.expr());
            }
        }
    }

    private List<Expr> args(StarlParser.ArgsContext ctx) {
        if (ctx == null) {
            return List.of();
        }
        List<Expr> args = new ArrayList<>(ctx.expr().size());
        for (StarlParser.ExprContext arg : ctx.expr()) {
            args.add(operand(arg));
        }
        return args;
    }

    private Expr intLiteral(Token token) {
        try {
            return new Expr.IntLit(span(token), Long.parseLong(token.getText()));
        } catch (NumberFormatException e) {
            reporter.report(DiagnosticCode.INT_LITERAL_TOO_LARGE, span(token), LineTokens.shortened(token.getText()));
            return new Expr.IntLit(span(token), 0);
        }
    }

    private static String withoutLeadingZeros(String digits) {
        int i = 0;
        while (i < digits.length() - 1 && digits.charAt(i) == '0') {
            i++;
        }
        return digits.substring(i);
    }

    /**
     * A Float literal, judged as javac judges the literal it becomes in the generated code: an
     * error if it rounds to infinity, or to zero although it has a digit other than 0.
     */
    private Expr floatLiteral(Token token) {
        String text = token.getText();
        double value = Double.parseDouble(text);
        if (Double.isInfinite(value)) {
            reporter.report(DiagnosticCode.FLOAT_LITERAL_TOO_LARGE, span(token), LineTokens.shortened(text));
            value = 0;
        } else if (value == 0 && !writesZero(text)) {
            reporter.report(DiagnosticCode.FLOAT_LITERAL_TOO_SMALL, span(token), LineTokens.shortened(text));
        }
        return new Expr.FloatLit(span(token), value, text);
    }

    /** True if the digits before the exponent are all 0, as javac's parser decides it. */
    static boolean writesZero(String text) {
        int i = 0;
        while (i < text.length() && (text.charAt(i) == '0' || text.charAt(i) == '.')) {
            i++;
        }
        return i == text.length() || text.charAt(i) < '1' || text.charAt(i) > '9';
    }

    private Expr stringLiteral(Token token) {
        String text = token.getText();
        StringBuilder value = new StringBuilder(text.length());
        for (int i = 1; i < text.length() - 1; i++) {
            char c = text.charAt(i);
            if (c != '\\') {
                value.append(c);
                continue;
            }
            char escaped = text.charAt(++i);
            switch (escaped) {
                case 'n' -> value.append('\n');
                case '"' -> value.append('"');
                case '\\' -> value.append('\\');
                default -> reporter.report(DiagnosticCode.INVALID_ESCAPE,
                        new Span(token.getLine(), token.getCharPositionInLine() + i, 2), escaped);
            }
        }
        if (value.length() > Limits.MAX_STRING_LENGTH) {
            reporter.report(DiagnosticCode.STRING_TOO_LONG, span(token), value.length(), Limits.MAX_STRING_LENGTH);
        }
        return new Expr.StringLit(span(token), value.toString());
    }

    private static Span span(Token token) {
        return LineTokens.span(token);
    }
}
