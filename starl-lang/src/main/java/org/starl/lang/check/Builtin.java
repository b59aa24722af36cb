package org.starl.lang.check;

import static org.starl.lang.check.Type.Basic.BOOL;
import static org.starl.lang.check.Type.Basic.FLOAT;
import static org.starl.lang.check.Type.Basic.INT;
import static org.starl.lang.check.Type.Basic.OBSTACLES;
import static org.starl.lang.check.Type.Basic.POSITION;
import static org.starl.lang.check.Type.Basic.STRING;
import static org.starl.lang.check.Type.Basic.VOID;

import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * The built-in functions of the language (docs/language.md). Most have one signature; {@code point},
 * {@code abs}, {@code min}, {@code max}, {@code log}, and {@code doReachAvoid},
 * {@code union} and {@code within} (whose unsafe sets may be the literal {@code 0}) have
 * more than one and are checked by name in the {@link Checker}.
 */
public enum Builtin {
    GET_ID("getId", INT),
    NUM_BOTS("numBots", INT),
    GET_TIME("getTime", FLOAT),
    GET_POS("getPos", POSITION),
    GET_INPUT("getInput", new Type.ListOf(POSITION)),
    GET_OBSTACLES("getObstacles", OBSTACLES),
    PLATFORM("platform", STRING),
    DO_REACH_AVOID("doReachAvoid", VOID, POSITION, OBSTACLES),
    LEADER("leader", INT),
    BARRIER("barrier", BOOL, INT),
    PROPOSE("propose", VOID, INT, INT),
    DECIDED("decided", BOOL, INT),
    DECISION("decision", INT, INT),
    DIST("dist", FLOAT, POSITION, POSITION),
    PLANAR_DIST("planarDist", FLOAT, POSITION, POSITION),
    BALL("ball", OBSTACLES, POSITION, FLOAT),
    COLUMN("column", OBSTACLES, POSITION, FLOAT),
    UNION("union", OBSTACLES, OBSTACLES, OBSTACLES),
    WITHIN("within", BOOL, POSITION, OBSTACLES, FLOAT),
    POINT("point", POSITION, FLOAT, FLOAT, FLOAT),
    SQRT("sqrt", FLOAT, FLOAT),
    ABS("abs", FLOAT, FLOAT),
    MIN("min", FLOAT, FLOAT, FLOAT),
    MAX("max", FLOAT, FLOAT, FLOAT),
    SIN("sin", FLOAT, FLOAT),
    COS("cos", FLOAT, FLOAT),
    ATAN2("atan2", FLOAT, FLOAT, FLOAT),
    FLOOR("floor", FLOAT, FLOAT),
    CEIL("ceil", FLOAT, FLOAT),
    RANDOM("random", FLOAT),
    LOG("log", VOID, Type.Basic.ERROR);

    private static final Map<String, Builtin> BY_NAME = new TreeMap<>();

    static {
        for (Builtin builtin : values()) {
            BY_NAME.put(builtin.starlName, builtin);
        }
    }

    private final String starlName;
    private final Type result;
    private final List<Type> params;

    Builtin(String starlName, Type result, Type... params) {
        this.starlName = starlName;
        this.result = result;
        this.params = List.of(params);
    }

    /** The built-in called {@code name}, or null. */
    public static Builtin named(String name) {
        return BY_NAME.get(name);
    }

    /** The name a program calls it by. */
    public String starlName() {
        return starlName;
    }

    /** The result type of its main signature. */
    public Type result() {
        return result;
    }

    /** The parameter types of its main signature. */
    public List<Type> params() {
        return params;
    }
}
