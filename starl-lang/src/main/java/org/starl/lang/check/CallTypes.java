package org.starl.lang.check;

import java.util.List;
import org.starl.lang.ast.Expr;
import org.starl.lang.check.Type.Basic;
import org.starl.lang.diag.DiagnosticCode;
import org.starl.lang.diag.NearestName;
import org.starl.lang.diag.Reporter;

/**
 * Types calls for {@link ExprTypes}: of the program's functions, of the built-ins (some of
 * which take any number, Int or Float, or {@code 0} for an empty unsafe set) and of a list's
 * methods; reports wrong argument counts and types.
 */
final class CallTypes {
    private static final List<String> LIST_METHODS = List.of("size", "add", "remove", "clear");
    private final Analysis analysis;
    private final Reporter reporter;
    private final ExprTypes exprs;

    CallTypes(Analysis analysis, Reporter reporter, ExprTypes exprs) {
        this.analysis = analysis;
        this.reporter = reporter;
        this.exprs = exprs;
    }

    /** The type of a call of a function or a built-in, after checking its arguments. */
    Type callType(Expr.Call call) {
        Object callee = analysis.callee(call);
        List<Type> args = call.args().stream().map(exprs::value).toList();
        if (callee instanceof FunctionSymbol target) {
            List<Type> params = target.params().stream().map(Symbol::type).toList();
            checkArguments(call, params, args);
            return target.result();
        }
        if (callee instanceof Builtin builtin) {
            return builtinType(call, builtin, args);
        }
        return Basic.ERROR;
    }

    private Type builtinType(Expr.Call call, Builtin builtin, List<Type> args) {
        switch (builtin) {
            case POINT -> {
                if (args.size() == 2 || args.size() == 3) {
                    checkArguments(call, List.<Type>of(Basic.FLOAT, Basic.FLOAT, Basic.FLOAT).subList(0, args.size()), args);
                } else {
                    reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), "point", "2 or 3 arguments", given(args.size()));
                }
                return Basic.POSITION;
            }
            case ABS, MIN, MAX -> {
                checkArguments(call, builtin.params(), args);
                if (args.contains(Basic.ERROR)) {
                    // Int or Float as its arguments are: unknown with one of them.
                    return Basic.ERROR;
                }
                return args.size() == builtin.params().size() && args.stream().allMatch(t -> t == Basic.INT)
                        ? Basic.INT : Basic.FLOAT;
            }
            case DO_REACH_AVOID, UNION, WITHIN -> {
                // Where an unsafe set is expected, the literal 0 stands for the empty set.
                List<Type> params = builtin.params();
                if (args.size() != params.size()) {
                    reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), builtin.starlName(),
                            arguments(params.size()), given(args.size()));
                    return builtin.result();
                }
                for (int i = 0; i < params.size(); i++) {
                    if (params.get(i) == Basic.OBSTACLES) {
                        expectUnsafeSet(call, i, args.get(i));
                    } else {
                        expectArgument(call, i, params.get(i), args.get(i), params.get(i).toString());
                    }
                }
                return builtin.result();
            }
            case LOG -> {
                if (args.size() != 1) {
                    reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), "log", "1 argument", given(args.size()));
                }
                return Basic.VOID;
            }
            default -> {
                checkArguments(call, builtin.params(), args);
                return builtin.result();
            }
        }
    }

    private void checkArguments(Expr.Call call, List<Type> params, List<Type> args) {
        if (params.size() != args.size()) {
            reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), call.name(), arguments(params.size()),
                    given(args.size()));
            return;
        }
        for (int i = 0; i < params.size(); i++) {
            expectArgument(call, i, params.get(i), args.get(i), params.get(i).toString());
        }
    }

    private void expectArgument(Expr.Call call, int i, Type param, Type arg, String expected) {
        if (!Type.assignable(param, arg)) {
            reporter.report(DiagnosticCode.ARGUMENT_TYPE, call.args().get(i).span(), i + 1, call.name(), expected, arg);
        }
    }

    private void expectUnsafeSet(Expr.Call call, int i, Type arg) {
        if (!isEmptySetLiteral(call.args().get(i)) && arg != Basic.OBSTACLES && arg != Basic.ERROR) {
            reporter.report(DiagnosticCode.ARGUMENT_TYPE, call.args().get(i).span(), i + 1, call.name(),
                    "Obstacles or 0", arg);
        }
    }

    /** The literal {@code 0}, which built-ins take for the empty unsafe set. */
    private static boolean isEmptySetLiteral(Expr expr) {
        return expr instanceof Expr.IntLit lit && lit.value() == 0;
    }

    private static String arguments(int count) {
        return count == 0 ? "no arguments" : count == 1 ? "1 argument" : count + " arguments";
    }

    private static String given(int count) {
        return count == 0 ? "none were" : count == 1 ? "1 was" : count + " were";
    }

    /** The type of a call of a list's method on a target of type {@code target}, already typed, after checking its arguments. */
    Type methodType(Expr.MethodCall call, Type target) {
        List<Type> args = call.args().stream().map(exprs::value).toList();
        if (target == Basic.ERROR) {
            return Basic.ERROR;
        }
        if (!(target instanceof Type.ListOf list) || !LIST_METHODS.contains(call.method())) {
            reporter.reportSuggesting(DiagnosticCode.NO_SUCH_METHOD, call.span(),
                    () -> target instanceof Type.ListOf ? NearestName.among(call.method(), LIST_METHODS) : null,
                    target, call.method());
            return Basic.ERROR;
        }
        List<Type> params = switch (call.method()) {
            case "add" -> List.of(list.element());
            case "remove" -> List.<Type>of(Basic.INT);
            default -> List.of();
        };
        if (params.size() != args.size()) {
            reporter.report(DiagnosticCode.ARGUMENT_COUNT, call.span(), call.method(), arguments(params.size()),
                    given(args.size()));
        } else if (!params.isEmpty() && !Type.assignable(params.get(0), args.get(0))) {
            reporter.report(DiagnosticCode.ARGUMENT_TYPE, call.args().get(0).span(), 1, call.method(), params.get(0),
                    args.get(0));
        }
        return call.method().equals("size") ? Basic.INT : Basic.VOID;
    }
}
