package org.starl.lang;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * StarL names that equal a name of the generated Java, of the runtime or of Java itself
 * compile and run, and the program still speaks of them by their StarL names: in log lines,
 * in the names of its blocks and in how enum values print.
 */
class NameClashTest {
    /**
     * Java keywords; java.lang and runtime types the generated code uses; the program class's
     * own name ({@code clash.starl} is class {@code Clash}); the methods, fields, classes and
     * temporaries the generator makes up; inherited and statically imported methods; package
     * roots; and names that look mangled already.
     */
    private static final List<String> NAMES = List.of(
            "class", "int", "new", "default", "var", "record", "this", "MwVariable", "SwVariable", "Block", "String",
            "Builtins", "Object", "Math", "System", "Override", "List", "Lists", "ArrayList", "Integer", "Long",
            "Double", "Boolean", "Runnable", "BooleanSupplier", "IllegalStateException", "AppContext", "StarlProgram",
            "ItemPosition", "Obstacles", "ValueType", "Int", "Float", "Bool", "Clash", "Blocks1", "Initialiser1",
            "VALUES", "text1", "one", "block", "blocks", "run", "addTo", "part1", "getAsBoolean", "index", "copy", "each",
            "ctx", "name", "toString", "equals", "hashCode", "wait", "str", "div", "mod", "at", "org", "java", "x_",
            "x_2", "Clash_");

    @Test
    void variablesEnumsAndParametersNamedLikeJavaOrTheRuntime() {
        StringBuilder program = new StringBuilder();
        for (int i = 0; i < NAMES.size(); i++) {
            program.append(NAMES.get(i)).append(": enum{a").append(i).append(", b").append(i).append("} = a").append(i)
                    .append('\n');
        }
        for (int i = 0; i < NAMES.size(); i++) {
            String name = NAMES.get(i);
            program.append("fun g").append(i).append("(").append(name).append(": Int): Int\n    k: Int = ").append(name)
                    .append(" + 1\n    return k\nend\n");
        }
        program.append("n: Int = 0\n\ngo()\n    pre n == 0\n    eff n = 1\n");
        List<String> expected = new ArrayList<>();
        for (int i = 0; i < NAMES.size(); i++) {
            String name = NAMES.get(i);
            program.append("        ").append(name).append(" = b").append(i).append('\n')
                    .append("        log(\"").append(name).append(" \" + ").append(name).append(" + \" \" + g").append(i)
                    .append("(41))\n");
            expected.add(name + " b" + i + " 42");
        }
        Robots.Robot robot = LargeProgramTest.run(LargeProgramTest.compile("clash.starl", program.toString()), 3);
        assertThat(robot.log).containsExactlyElementsOf(expected);
    }

    @Test
    void functionsNamedLikeJavaOrTheRuntime() {
        StringBuilder program = new StringBuilder("n: Int = 0\n\n");
        for (int i = 0; i < NAMES.size(); i++) {
            program.append("fun ").append(NAMES.get(i)).append("(copy: Int): Int\n    return copy + ").append(i)
                    .append("\nend\n");
        }
        program.append("go()\n    pre n == 0\n    eff n = 1\n");
        List<String> expected = new ArrayList<>();
        for (int i = 0; i < NAMES.size(); i++) {
            program.append("        log(\"").append(NAMES.get(i)).append(" \" + ").append(NAMES.get(i)).append("(1))\n");
            expected.add(NAMES.get(i) + " " + (1 + i));
        }
        Robots.Robot robot = LargeProgramTest.run(LargeProgramTest.compile("clash.starl", program.toString()), 3);
        assertThat(robot.log).containsExactlyElementsOf(expected);
    }

    @Test
    void blocksNamedLikeJavaOrTheRuntimeListedByReference() {
        blocksFireUnderTheirNames(0);
    }

    @Test
    void blocksNamedLikeJavaOrTheRuntimeInTheSwitchedLayout() {
        // Past 200 blocks the blocks are classes of their own, with members such as run() and addTo().
        blocksFireUnderTheirNames(250);
    }

    private static void blocksFireUnderTheirNames(int padding) {
        StringBuilder program = new StringBuilder("n: Int = 0\nlocal: Int = 0\n\n");
        for (int i = 0; i < NAMES.size(); i++) {
            program.append(NAMES.get(i)).append("()\n    pre n == ").append(i).append("\n    eff n = n + 1\n")
                    .append("        index: Int = n\n        log(\"").append(NAMES.get(i)).append(" \" + index)\n");
        }
        for (int i = 0; i < padding; i++) {
            program.append("pad").append(i).append("()\n    pre n < 0\n    eff n = 0\n");
        }
        Robots.Robot robot = LargeProgramTest.run(LargeProgramTest.compile("clash.starl", program.toString()),
                NAMES.size() + 2);
        List<String> expected = new ArrayList<>();
        for (int i = 0; i < NAMES.size(); i++) {
            expected.add(NAMES.get(i) + " " + (i + 1));
        }
        assertThat(robot.log).containsExactlyElementsOf(expected);
        assertThat(robot.blocks).containsExactlyElementsOf(NAMES);
    }
}
