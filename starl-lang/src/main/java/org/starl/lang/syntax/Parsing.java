package org.starl.lang.syntax;

import java.util.List;
import org.antlr.v4.runtime.BailErrorStrategy;
import org.antlr.v4.runtime.CommonTokenStream;
import org.antlr.v4.runtime.ListTokenSource;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.atn.PredictionMode;
import org.antlr.v4.runtime.misc.ParseCancellationException;
import org.starl.lang.ast.Program;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.Reporter;

/** The parse stage: source text to AST, with lexical and syntax errors reported. */
public final class Parsing {
    private Parsing() {
    }

    /**
     * Parses the source of {@code reporter}.
     *
     * @return the program, or null if the source has lexical or syntax errors (all reported)
     */
    public static Program parse(Reporter reporter) {
        int errorsBefore = reporter.errorCount();
        List<Token> tokens = LineTokens.of(reporter);
        if (!NestingGuard.withinLimits(tokens, reporter)) {
            return null;
        }
        StarlParser.ProgramContext tree;
        // Two stages, as the ANTLR book advises: the fast SLL mode is right for nearly every
        // input; only when it fails is the input parsed again in full LL mode, which also
        // reports the errors.
        StarlParser parser = parser(tokens);
        parser.getInterpreter().setPredictionMode(PredictionMode.SLL);
        parser.setErrorHandler(new BailErrorStrategy());
        try {
            tree = parser.program();
        } catch (ParseCancellationException e) {
            parser = parser(tokens);
            parser.getInterpreter().setPredictionMode(PredictionMode.LL);
            parser.setErrorHandler(new SyntaxErrors(reporter, parser.getInputStream()));
            try {
                tree = parser.program();
            } catch (StackOverflowError deep) {
                tooDeep(reporter, parser);
                return null;
            }
        } catch (StackOverflowError deep) {
            tooDeep(reporter, parser);
            return null;
        }
        if (reporter.errorCount() > errorsBefore) {
            return null;
        }
        Program program = new AstBuilder(reporter).program(tree);
        return reporter.errorCount() > errorsBefore ? null : program;
    }

    /**
     * Should nesting that {@link NestingGuard} lets through still exhaust the parser's stack,
     * say so where it gave up.
     */
    private static void tooDeep(Reporter reporter, StarlParser parser) {
        reporter.report(DiagnosticCode.TOO_DEEP, LineTokens.span(parser.getCurrentToken()), "expression",
                Limits.MAX_EXPRESSION_DEPTH);
    }

    private static StarlParser parser(List<Token> tokens) {
        CommonTokenStream stream = new CommonTokenStream(new ListTokenSource(tokens));
        stream.fill();
        StarlParser parser = new StarlParser(stream);
        parser.removeErrorListeners();
        return parser;
    }
}
