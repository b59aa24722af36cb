package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Supplier;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.Tuple;
import org.starl.lang.diag.SourceFile;
import org.starl.lang.syntax.Limits;
import org.starl.runtime.random.RandomSource;

/**
 * javac never rejects what the checker accepted: random well-typed programs within the limits,
 * every expression form nested up to the expression limit and every statement form up to the
 * statement limit, compile to a jar without an error and without an internal error.
 */
class WellTypedProgramsTest {

    @Property(tries = 50)
    void wellTypedProgramsWithinTheLimitsCompile(@ForAll long seed,
                                                 @ForAll("expressionDepths") int expressionDepth,
                                                 @ForAll("statementDepths") int statementDepth)
            throws InterruptedException {
        String text = generated(() -> new Programs(RandomSource.seeded(seed)).program(expressionDepth, statementDepth));
        StringBuilder errors = new StringBuilder();
        CompilationResult result = assertTimeoutPreemptively(Duration.ofSeconds(60),
                () -> new StarlCompiler().compile(new SourceFile("random.starl", text),
                        d -> errors.append(d.format()).append('\n')));
        assertThat(result.errors()).as("%s\nin\n%s", errors, text).isEmpty();
        assertThat(result.jar()).isPresent();
    }

    /** Runs the generator, which recurses as deep as the programs it writes nest, on a thread with room for that. */
    private static String generated(Supplier<String> generator) throws InterruptedException {
        AtomicReference<String> text = new AtomicReference<>();
        Thread thread = new Thread(null, () -> text.set(generator.get()), "generator", 64L * 1024 * 1024);
        thread.start();
        thread.join();
        assertThat(text.get()).as("generated").isNotNull();
        return text.get();
    }

    /** Mostly programs nested a twentieth of the limit, which javac compiles quickly, and now and then one up to the limit itself. */
    @Provide
    Arbitrary<Integer> expressionDepths() {
        return depths(Limits.MAX_EXPRESSION_DEPTH);
    }

    @Provide
    Arbitrary<Integer> statementDepths() {
        return depths(Limits.MAX_STATEMENT_DEPTH);
    }

    private static Arbitrary<Integer> depths(int limit) {
        return Arbitraries.frequencyOf(
                Tuple.of(12, Arbitraries.integers().between(0, limit / 20)),
                Tuple.of(1, Arbitraries.integers().between(limit - limit / 10, limit)));
    }

    /** The types the generated expressions have. */
    enum Kind { INT, FLOAT, BOOL, STRING }

    /** Printed expression: its text, how tightly it binds, and how many levels deep its deepest operand is. */
    record Ex(String text, int precedence, int height) {
    }

    /** Generates programs from a seeded random source. */
    static final class Programs {
        private static final int OR = 3;
        private static final int AND = 4;
        private static final int EQUALITY = 5;
        private static final int RELATIONAL = 6;
        private static final int ADDITIVE = 7;
        private static final int MULTIPLICATIVE = 8;
        private static final int PREFIX = 9;
        private static final int PRIMARY = 10;
        private static final String[] INT_LEAVES = {"0", "7", "n", "9223372036854775807", "010"};
        private static final String[] FLOAT_LEAVES = {"0.5", "1e3", "f", "4.9e-324", "1.7976931348623157e308",
            "0.0e-400", "2.5e-3"};
        private static final String[] BOOL_LEAVES = {"true", "false", "b"};
        private static final String[] STRING_LEAVES = {"\"a\"", "s", "\"\"", "\"q\\\"\\n\\\\\""};

        private final RandomSource random;
        private int names;
        /** The form a deep expression of each kind repeats, and for how many more levels. */
        private final int[] runForm = new int[Kind.values().length];
        private final int[] runLeft = new int[Kind.values().length];

        Programs(RandomSource random) {
            this.random = random;
        }

        String program(int expressionDepth, int statementDepth) {
            StringBuilder text = new StringBuilder("""
                    n: Int = 3
                    f: Float = 1.5
                    b: Bool = true
                    s: String = "s"
                    xs: Int[]
                    p: ItemPosition

                    fun twice(v: Int): Int
                        return v + v
                    end

                    fun half(v: Float): Float
                        return v / 2
                    end

                    """);
            for (int i = 0; i < 3; i++) {
                Kind kind = kind();
                text.append("top").append(i).append(": ").append(typeName(kind)).append(" = ")
                        .append(expr(kind, random.nextInt(4), 0).text()).append('\n');
            }
            text.append("\ngo()\n    pre ").append(expr(Kind.BOOL, random.nextInt(4), 0).text()).append("\n    eff n = 0\n");
            List<String> lines = new ArrayList<>();
            statements(lines, 2, 0, statementDepth, expressionDepth);
            lines.forEach(line -> text.append(line).append('\n'));
            return text.toString();
        }

        // ---- statements -------------------------------------------------------------------

        /**
         * Statements on level {@code depth} (indented {@code indent} steps), one of which
         * leads down a spine to a statement on level {@code spine} holding an expression
         * {@code deep} levels deep.
         */
        private void statements(List<String> out, int indent, int depth, int spine, int deep) {
            if (random.chance(0.3)) {
                out.add(pad(indent) + simple(depth));
            }
            if (depth == spine) {
                Kind kind = kind();
                out.add(pad(indent) + "v" + names++ + ": " + typeName(kind) + " = " + expr(kind, deep, 0).text());
            } else {
                compound(out, indent, depth, spine, deep);
            }
            if (random.chance(0.3)) {
                out.add(pad(indent) + simple(depth));
            }
        }

        /** A compound statement on level {@code depth} whose innermost statements go on down the spine. */
        private void compound(List<String> out, int indent, int depth, int spine, int deep) {
            switch (random.nextInt(6)) {
                case 0 -> {
                    // One-line ifs, as many as the spine still goes down, with their statement at the end.
                    int levels = 1 + random.nextInt(Math.min(5, spine - depth));
                    StringBuilder line = new StringBuilder(pad(indent));
                    for (int i = 0; i < levels; i++) {
                        line.append("if ").append(condition()).append(" then ");
                    }
                    if (depth + levels == spine) {
                        Kind kind = kind();
                        line.append("v").append(names++).append(": ").append(typeName(kind)).append(" = ")
                                .append(expr(kind, deep, 0).text());
                        out.add(line.toString());
                        return;
                    }
                    line.append(simple(depth + levels));
                    out.add(line.toString());
                    // The spine goes on in the next statement, on this level.
                    statements(out, indent, depth, spine, deep);
                }
                case 1 -> {
                    // An if whose last elseif holds the spine: each elseif is a level deeper.
                    int elseifs = random.nextInt(Math.min(4, spine - depth));
                    out.add(pad(indent) + "if " + condition() + " then");
                    out.add(pad(indent + 1) + simple(depth + 1));
                    for (int i = 1; i <= elseifs; i++) {
                        out.add(pad(indent) + "elseif " + condition() + " then");
                        if (i < elseifs) {
                            out.add(pad(indent + 1) + simple(depth + 1 + i));
                        }
                    }
                    if (elseifs == 0) {
                        out.add(pad(indent) + "else");
                    }
                    statements(out, indent + 1, depth + 1 + elseifs, spine, deep);
                    out.add(pad(indent) + "end");
                }
                case 2 -> {
                    out.add(pad(indent) + "while n < " + random.nextInt(9) + " && " + condition());
                    statements(out, indent + 1, depth + 1, spine, deep);
                    out.add(pad(indent) + "end");
                }
                case 3 -> {
                    out.add(pad(indent) + "for i" + names++ + " = " + expr(Kind.INT, random.nextInt(3), 0).text()
                            + " to " + expr(Kind.INT, random.nextInt(3), 0).text());
                    statements(out, indent + 1, depth + 1, spine, deep);
                    out.add(pad(indent) + "end");
                }
                case 4 -> {
                    out.add(pad(indent) + "foreach e" + names++ + " in xs");
                    statements(out, indent + 1, depth + 1, spine, deep);
                    out.add(pad(indent) + "end");
                }
                default -> {
                    out.add(pad(indent) + "if " + condition() + " then");
                    out.add(pad(indent + 1) + simple(depth + 1));
                    out.add(pad(indent) + "else");
                    statements(out, indent + 1, depth + 1, spine, deep);
                    out.add(pad(indent) + "end");
                }
            }
        }

        /** A condition that is never a constant (a constant 'while true' would make what follows unreachable). */
        private String condition() {
            return "b" + (random.chance(0.5) ? " || " : " and ") + expr(Kind.BOOL, random.nextInt(3), OR + 1).text();
        }

        /** A statement with nothing nested in it, on level {@code depth}; a one-line 'if' when there is room. */
        private String simple(int depth) {
            int choice = random.nextInt(depth < Limits.MAX_STATEMENT_DEPTH ? 9 : 8);
            return switch (choice) {
                case 0 -> "n = " + expr(Kind.INT, random.nextInt(4), 0).text();
                case 1 -> "f += " + expr(random.chance(0.5) ? Kind.INT : Kind.FLOAT, random.nextInt(4), 0).text();
                case 2 -> "b = " + expr(Kind.BOOL, random.nextInt(4), 0).text();
                case 3 -> "s = " + expr(Kind.STRING, random.nextInt(4), 0).text();
                case 4 -> random.chance(0.5) ? "n++" : "f--";
                case 5 -> {
                    // A list element, where Java needs a Long whatever the Int expression is.
                    String value = expr(Kind.INT, random.nextInt(3), 0).text() + (random.chance(0.5) ? "" : " + xs.size()");
                    yield random.chance(0.5) ? "xs.add(" + value + ")" : "xs[0] = " + value;
                }
                case 6 -> "log(" + expr(kind(), random.nextInt(3), 0).text() + ")";
                case 7 -> {
                    Kind kind = kind();
                    yield "v" + names++ + ": " + typeName(kind) + " = " + expr(kind, random.nextInt(4), 0).text();
                }
                default -> "if " + condition() + " then n = 1 else " + "f = " + expr(Kind.FLOAT, 1, 0).text();
            };
        }

        // ---- expressions ------------------------------------------------------------------

        /**
         * An expression of {@code kind} whose deepest operand is exactly {@code height} levels
         * deep (as docs/language.md counts them) and that binds at least as tightly as
         * {@code precedence}, so that it can stand where the caller puts it without parentheses.
         */
        Ex expr(Kind kind, int height, int precedence) {
            if (height == 0) {
                return leaf(kind);
            }
            // Parentheses satisfy any precedence, at the cost of a level.
            if (random.chance(0.1)) {
                return paren(expr(kind, height - 1, 0));
            }
            return switch (kind) {
                case INT -> intForm(height, precedence);
                case FLOAT -> floatForm(height, precedence);
                case BOOL -> boolForm(height, precedence);
                case STRING -> stringForm(height, precedence);
            };
        }

        /**
         * Which of {@code options} forms an expression of {@code kind} takes. Deep down, a form
         * is repeated for a random run of levels before another is chosen, as deep nesting
         * tends to be: javac's time grows faster than linearly with every change between a
         * generic call (the {@code at} of {@code xs[i]}) and an overloaded one ({@code min}),
         * and a thousand random changes would take a minute a program.
         */
        private int choose(Kind kind, int options, int h) {
            int k = kind.ordinal();
            if (h < 3) {
                return random.nextInt(options);
            }
            if (runLeft[k] <= 0) {
                runForm[k] = random.nextInt(options);
                runLeft[k] = 1 + random.nextInt(200);
            }
            runLeft[k]--;
            return runForm[k];
        }

        /**
         * A form that binds with {@code formPrecedence}, made by {@code make} if that is at
         * least {@code needed}, else parentheses round a shallower expression: decided before
         * anything is generated, so that the work stays linear in the height.
         */
        private Ex form(int formPrecedence, int needed, Kind kind, int h, java.util.function.Supplier<Ex> make) {
            return formPrecedence >= needed ? make.get() : paren(expr(kind, h - 1, 0));
        }

        private Ex intForm(int h, int needed) {
            return switch (choose(Kind.INT, 8, h)) {
                case 0 -> form(PREFIX, needed, Kind.INT, h, () -> prefix("- ", expr(Kind.INT, h - 1, PREFIX)));
                case 1 -> binary(Kind.INT, h, pick("+", "-", "*", "/", "%"), needed);
                case 2 -> call("abs", expr(Kind.INT, h - 1, 0));
                case 3 -> call2(random.chance(0.5) ? "min" : "max", Kind.INT, h);
                case 4 -> call("twice", expr(Kind.INT, h - 1, 0));
                case 5 -> new Ex("xs[" + expr(Kind.INT, h - 1, 0).text() + "]", PRIMARY, h);
                // A method call holds its target one level deep.
                case 6 -> h == 1 ? new Ex("xs.size()", PRIMARY, 1) : binary(Kind.INT, h, "*", needed);
                // The smallest Int is a literal, on no level of its own.
                default -> form(ADDITIVE, needed, Kind.INT, h,
                        () -> new Ex(expr(Kind.INT, h - 1, ADDITIVE).text() + " - -9223372036854775808", ADDITIVE, h));
            };
        }

        private Ex floatForm(int h, int needed) {
            switch (choose(Kind.FLOAT, 7, h)) {
                case 0 -> {
                    return form(PREFIX, needed, Kind.FLOAT, h, () -> prefix("-", expr(Kind.FLOAT, h - 1, PREFIX)));
                }
                case 1 -> {
                    return binary(Kind.FLOAT, h, pick("+", "-", "*", "/"), needed);
                }
                case 2 -> {
                    return call(pick("abs", "sqrt", "floor", "ceil", "sin", "cos", "half"), expr(Kind.FLOAT, h - 1, 0));
                }
                case 3 -> {
                    return call2(pick("min", "max", "atan2"), Kind.FLOAT, h);
                }
                case 4 -> {
                    if (h >= 2) {
                        // The field of a call: the call one level deep, its arguments two.
                        Ex deep = expr(Kind.FLOAT, h - 2, 0);
                        return new Ex("point(" + deep.text() + ", 0.0, " + small(Kind.FLOAT, h - 2) + ")." + pick("x", "y", "z"),
                                PRIMARY, h);
                    }
                    return new Ex("p." + pick("x", "y", "z"), PRIMARY, 1);
                }
                case 5 -> {
                    // An Int widened to a Float beside a Float.
                    return form(ADDITIVE, needed, Kind.FLOAT, h,
                            () -> new Ex(expr(Kind.INT, h - 1, ADDITIVE + 1).text() + " + 0.25", ADDITIVE, h));
                }
                default -> {
                    if (h >= 2) {
                        // A call of a call: the inner one level deep, its arguments two.
                        Ex deep = expr(Kind.FLOAT, h - 2, 0);
                        return new Ex("dist(point(" + deep.text() + ", 1.0, 2.0), p)", PRIMARY, h);
                    }
                    return binary(Kind.FLOAT, h, "-", needed);
                }
            }
        }

        private Ex boolForm(int h, int needed) {
            return switch (choose(Kind.BOOL, 6, h)) {
                case 0 -> form(PREFIX, needed, Kind.BOOL, h,
                        () -> prefix(random.chance(0.5) ? "!" : "not ", expr(Kind.BOOL, h - 1, PREFIX)));
                case 1 -> binary(Kind.BOOL, h, pick("&&", "||", "and", "or"), needed);
                case 2 -> compare(Kind.INT, h, pick("<", "<=", ">", ">="), needed);
                case 3 -> compare(Kind.FLOAT, h, pick("<", ">=", "==", "!="), needed);
                case 4 -> compare(random.chance(0.5) ? Kind.STRING : Kind.BOOL, h, pick("==", "!="), needed);
                default -> form(PREFIX, needed, Kind.BOOL, h, () -> prefix("!", expr(Kind.BOOL, h - 1, PREFIX)));
            };
        }

        private Ex stringForm(int h, int needed) {
            if (choose(Kind.STRING, 2, h) == 0) {
                // Any value after a string: converted to text.
                return form(ADDITIVE, needed, Kind.STRING, h,
                        () -> new Ex("\"t\" + " + expr(kind(), h - 1, ADDITIVE + 1).text(), ADDITIVE, h));
            }
            return binary(Kind.STRING, h, "+", needed);
        }

        /** {@code left op right} of {@code kind}, one side {@code h - 1} deep, the other shallower. */
        private Ex binary(Kind kind, int h, String op, int needed) {
            int precedence = precedenceOf(op);
            return form(precedence, needed, kind, h, () -> {
                boolean deepLeft = random.chance(0.6);
                Ex left = deepLeft ? expr(kind, h - 1, precedence) : smallEx(kind, h, precedence);
                Ex right = deepLeft ? smallEx(kind, h, precedence + 1) : expr(kind, h - 1, precedence + 1);
                return new Ex(left.text() + " " + op + " " + right.text(), precedence, h);
            });
        }

        /** A comparison of two values of {@code kind}: Bool. */
        private Ex compare(Kind kind, int h, String op, int needed) {
            int precedence = precedenceOf(op);
            return form(precedence, needed, Kind.BOOL, h, () -> {
                Ex left = expr(kind, h - 1, precedence + 1);
                Ex right = smallEx(kind, h, precedence + 1);
                return new Ex(left.text() + " " + op + " " + right.text(), precedence, h);
            });
        }

        private Ex smallEx(Kind kind, int h, int precedence) {
            return expr(kind, random.nextInt(Math.min(h, 3)), precedence);
        }

        private String small(Kind kind, int h) {
            return expr(kind, random.nextInt(Math.min(h, 2) + 1), 0).text();
        }

        private Ex call(String name, Ex arg) {
            return new Ex(name + "(" + arg.text() + ")", PRIMARY, arg.height() + 1);
        }

        private Ex call(String name, Ex first, Ex second, int h) {
            return new Ex(name + "(" + first.text() + ", " + second.text() + ")", PRIMARY, h);
        }

        private Ex call2(String name, Kind kind, int h) {
            Ex deep = expr(kind, h - 1, 0);
            Ex other = smallEx(kind, h, 0);
            return random.chance(0.5) ? call(name, deep, other, h) : call(name, other, deep, h);
        }

        private static Ex prefix(String op, Ex operand) {
            if ("-".equals(op) && operand.text().equals("9223372036854775808")) {
                // Minus applied directly to 2^63 is the smallest Int, a literal: no level of its own.
                return new Ex("-9223372036854775808", PREFIX, 0);
            }
            // '- -x', never '--x' (that is the decrement).
            String space = op.equals("-") && operand.text().startsWith("-") ? " " : "";
            return new Ex(op + space + operand.text(), PREFIX, operand.height() + 1);
        }

        private static Ex paren(Ex inner) {
            return new Ex("(" + inner.text() + ")", PRIMARY, inner.height() + 1);
        }

        private Ex leaf(Kind kind) {
            return switch (kind) {
                case INT -> new Ex(pick(INT_LEAVES), PRIMARY, 0);
                case FLOAT -> new Ex(pick(FLOAT_LEAVES), PRIMARY, 0);
                case BOOL -> new Ex(pick(BOOL_LEAVES), PRIMARY, 0);
                case STRING -> new Ex(pick(STRING_LEAVES), PRIMARY, 0);
            };
        }

        private static int precedenceOf(String op) {
            return switch (op) {
                case "||", "or" -> OR;
                case "&&", "and" -> AND;
                case "==", "!=" -> EQUALITY;
                case "<", "<=", ">", ">=" -> RELATIONAL;
                case "+", "-" -> ADDITIVE;
                default -> MULTIPLICATIVE;
            };
        }

        private Kind kind() {
            return Kind.values()[random.nextInt(Kind.values().length)];
        }

        private static String typeName(Kind kind) {
            return switch (kind) {
                case INT -> "Int";
                case FLOAT -> "Float";
                case BOOL -> "Bool";
                case STRING -> "String";
            };
        }

        private String pick(String... options) {
            return options[random.nextInt(options.length)];
        }

        private static String pad(int indent) {
            return "    ".repeat(indent);
        }
    }
}
