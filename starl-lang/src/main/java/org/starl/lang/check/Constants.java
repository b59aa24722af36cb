package org.starl.lang.check;

import java.util.Set;
import org.starl.lang.ast.Expr;

/**
 * Compile-time values: the while conditions that Java will fold to a constant (Java rejects
 * a loop that can never run and treats one that never ends as never completing, so the
 * checker must agree with it), and the {@code sharedsw} indexes that are provably not the
 * robot's own id.
 */
final class Constants {
    private Constants() {
    }

    /**
     * The value of a condition made of literals and operators only, folded as Java folds the
     * generated code (Int division and remainder are calls there, so they never fold); null if
     * the condition is not such a constant.
     */
    static Boolean condition(Expr expr, Analysis analysis) {
        Object value = fold(expr, analysis);
        return value instanceof Boolean b ? b : null;
    }

    private static Object fold(Expr expr, Analysis analysis) {
        if (expr instanceof Expr.IntLit lit) {
            return lit.value();
        }
        if (expr instanceof Expr.FloatLit lit) {
            return lit.value();
        }
        if (expr instanceof Expr.BoolLit lit) {
            return lit.value();
        }
        if (expr instanceof Expr.Unary unary) {
            return foldUnary(unary, fold(unary.operand(), analysis));
        }
        if (expr instanceof Expr.Binary binary) {
            return foldBinary(binary, analysis);
        }
        return null;
    }

    private static Object foldUnary(Expr.Unary unary, Object operand) {
        if (unary.op() == Expr.UnaryOp.NOT) {
            return operand instanceof Boolean b ? !b : null;
        }
        if (operand instanceof Long l) {
            return -l;
        }
        return operand instanceof Double d ? -d : null;
    }

    private static Object foldBinary(Expr.Binary binary, Analysis analysis) {
        Object left = fold(binary.left(), analysis);
        Object right = fold(binary.right(), analysis);
        if (left == null || right == null) {
            return null;
        }
        if (left instanceof Boolean a && right instanceof Boolean b) {
            return switch (binary.op()) {
                case AND -> a && b;
                case OR -> a || b;
                case EQUAL -> a.equals(b);
                case NOT_EQUAL -> !a.equals(b);
                default -> null;
            };
        }
        if (!(left instanceof Number a) || !(right instanceof Number b)) {
            return null;
        }
        if (a instanceof Long x && b instanceof Long y) {
            return switch (binary.op()) {
                case ADD -> x + y;
                case SUBTRACT -> x - y;
                case MULTIPLY -> x * y;
                case EQUAL -> x.longValue() == y.longValue();
                case NOT_EQUAL -> x.longValue() != y.longValue();
                case LESS -> x < y;
                case LESS_EQUAL -> x <= y;
                case GREATER -> x > y;
                case GREATER_EQUAL -> x >= y;
                default -> null;
            };
        }
        double x = a.doubleValue();
        double y = b.doubleValue();
        return switch (binary.op()) {
            case ADD -> x + y;
            case SUBTRACT -> x - y;
            case MULTIPLY -> x * y;
            case DIVIDE -> x / y;
            case REMAINDER -> x % y;
            case EQUAL -> x == y;
            case NOT_EQUAL -> x != y;
            case LESS -> x < y;
            case LESS_EQUAL -> x <= y;
            case GREATER -> x > y;
            case GREATER_EQUAL -> x >= y;
            default -> null;
        };
    }

    /** The value of an Int expression of literals, with StarL's division; null if it has a name or a call. */
    private static Long intValue(Expr expr) {
        if (expr instanceof Expr.IntLit lit) {
            return lit.value();
        }
        if (expr instanceof Expr.Unary unary && unary.op() == Expr.UnaryOp.NEGATE) {
            Long operand = intValue(unary.operand());
            return operand == null ? null : -operand;
        }
        if (!(expr instanceof Expr.Binary binary)) {
            return null;
        }
        Long a = intValue(binary.left());
        Long b = intValue(binary.right());
        if (a == null || b == null) {
            return null;
        }
        return switch (binary.op()) {
            case ADD -> a + b;
            case SUBTRACT -> a - b;
            case MULTIPLY -> a * b;
            case DIVIDE -> b == 0 ? null : a / b;
            case REMAINDER -> b == 0 ? null : a % b;
            default -> null;
        };
    }

    /**
     * True if a {@code sharedsw} write at {@code index} is provably not to the robot's own slot:
     * the index is a constant (the same for every robot, so another robot's slot on all but
     * one), or the robot's id plus or minus a non-zero constant.
     */
    static boolean isForeignSlot(Expr index, Analysis analysis, Set<Symbol> assigned) {
        if (intValue(index) != null) {
            return true;
        }
        if (index instanceof Expr.Binary binary
                && (binary.op() == Expr.BinaryOp.ADD || binary.op() == Expr.BinaryOp.SUBTRACT)) {
            Long right = intValue(binary.right());
            if (isSelf(binary.left(), analysis, assigned) && right != null && right != 0) {
                return true;
            }
            Long left = intValue(binary.left());
            return binary.op() == Expr.BinaryOp.ADD && left != null && left != 0
                    && isSelf(binary.right(), analysis, assigned);
        }
        return false;
    }

    private static boolean isSelf(Expr expr, Analysis analysis, Set<Symbol> assigned) {
        if (expr instanceof Expr.Call call) {
            return analysis.callee(call) == Builtin.GET_ID;
        }
        if (expr instanceof Expr.Name name) {
            Symbol symbol = analysis.symbol(name);
            return symbol != null && symbol.initialisedWithId() && !assigned.contains(symbol);
        }
        return false;
    }

    /** A short text of an index expression, for messages. */
    static String text(Expr expr) {
        if (expr instanceof Expr.IntLit lit) {
            return Long.toString(lit.value());
        }
        if (expr instanceof Expr.Name name) {
            return name.name();
        }
        if (expr instanceof Expr.Call call) {
            return call.name() + "(" + (call.args().isEmpty() ? "" : "...") + ")";
        }
        if (expr instanceof Expr.Unary unary) {
            return unary.op().symbol() + text(unary.operand());
        }
        if (expr instanceof Expr.Binary binary) {
            return text(binary.left()) + " " + binary.op().symbol() + " " + text(binary.right());
        }
        return "...";
    }
}
