package org.starl.lang.diag;

/**
 * The catalogue of everything the compiler can say about a program: a stable code, a
 * message template whose {@code {0}}, {@code {1}}, ... are filled with the arguments, and a
 * severity. Every diagnostic the compiler reports comes from here; docs/language.md lists
 * them and the golden files under {@code src/test/resources/golden/invalid} show each one.
 */
public enum DiagnosticCode {
    // ---- lexical --------------------------------------------------------------------
    UNEXPECTED_CHARACTER("L01", "unexpected character '{0}'"),
    UNTERMINATED_STRING("L02", "this string is not closed: a '\"' is missing before the end of the line"),
    UNTERMINATED_COMMENT("L03", "this comment is not closed: '*/' is missing"),
    INVALID_ESCAPE("L04", "'\\{0}' is not an escape of StarL; the escapes are \\\", \\\\ and \\n"),
    INT_LITERAL_TOO_LARGE("L05", "the integer {0} is too large for an Int (at most 9223372036854775807)"),
    FLOAT_LITERAL_TOO_LARGE("L06", "the number {0} is too large for a Float"),
    FLOAT_LITERAL_TOO_SMALL("L07", "the number {0} is too small for a Float (it would be 0)"),
    NAME_TOO_LONG("L08", "this name is {0} characters long; a name has at most {1}"),
    STRING_TOO_LONG("L09", "this string is {0} characters long; a string literal holds at most {1}"),
    NOT_UTF8("L10", "this file is not UTF-8 text: {0} at byte offset {1} cannot be read as UTF-8"),
    SOURCE_TOO_LARGE("L11", "this file is too large: {0} bytes, more than the {1} a source file may have"),

    // ---- syntax ---------------------------------------------------------------------
    EXPECTED("S01", "expected {0}, found {1}"),
    MISSING_PRE("S02", "expected 'pre' and the guard of block '{0}' on the line after '{0}()', found {1}"),
    MISSING_EFF("S03", "expected 'eff' after the guard of block '{0}', found {1}"),
    MISSING_END("S04", "expected 'end' to close the {0} that starts on line {1}, found {2}"),
    MISSING_THEN("S05", "expected 'then' after the condition of '{0}', found {1}"),
    UNINDENTED_LINE("S06", "this line starts at column 1, so it starts a new top-level item; indent the lines of a block or a function"),
    BAD_ITEM_START("S07", "expected a top-level item (a declaration 'name: Type', 'fun', 'sharedsw', 'sharedmw', or a block 'name()'), found {0}"),
    TOO_DEEP("S08", "this {0} nests more than {1} levels deep, more than the compiler takes; split it up"),
    TOO_MANY_PARAMETERS("S09", "function '{0}' has {1} parameters, more than the {2} a function may have"),
    MISSPELT_KEYWORD("S10", "'{0}' is not a keyword; did you mean '{1}'?"),
    FOREIGN_ELSE_IF("S11", "StarL has no '{0}': a further branch of an 'if' is written '{1}'"),

    // ---- names ----------------------------------------------------------------------
    UNDECLARED("N01", "'{0}' is not declared"),
    UNDECLARED_FUNCTION("N02", "function '{0}' is not declared"),
    NOT_A_FUNCTION("N03", "'{0}' is {1}, not a function"),
    NOT_A_VALUE("N04", "'{0}' is a function; call it as '{0}(...)'"),
    DUPLICATE("N05", "'{0}' is already declared on line {1}"),
    BUILTIN_REDECLARED("N06", "'{0}' is a built-in {1} and cannot be declared again"),
    USED_BEFORE_DECLARATION("N07", "'{0}' is used before its declaration on line {1}"),
    HIDES_GLOBAL("N08", "local '{0}' hides the top-level {1} declared on line {2}", Severity.WARNING),
    UNKNOWN_TYPE("N09", "'{0}' is not a type; the types are Int, Float, Bool, String, ItemPosition, Obstacles and lists of them"),
    NESTED_LIST("N10", "lists of lists ('{0}') are not supported"),
    ENUM_NOT_ALLOWED("N11", "an enum type can be declared only by a top-level variable, not by {0}"),
    SHARED_TYPE("N12", "a shared variable cannot hold {0}; it holds Int, Float, Bool, String, ItemPosition or a list of them"),
    SHARED_NOT_TOP_LEVEL("N13", "shared variable '{0}' must be declared at the top level"),
    SW_INDEX_NOT_PID("N14", "a sharedsw variable has one slot per robot: declare it as 'sharedsw {0}[pid]: ...'"),
    MW_INDEXED("N15", "a sharedmw variable is one value for the whole group: declare it as 'sharedmw {0}: ...', without an index"),

    // ---- types ----------------------------------------------------------------------
    ASSIGN_TYPE("T01", "cannot assign a value of type {0} to {1} of type {2}"),
    OPERATOR_TYPES("T02", "operator '{0}' cannot be applied to {1} and {2}"),
    UNARY_OPERATOR_TYPE("T03", "operator '{0}' cannot be applied to {1}"),
    CONDITION_NOT_BOOL("T04", "the {0} must be Bool, but is {1}"),
    ARGUMENT_COUNT("T05", "'{0}' takes {1}, but {2} given"),
    ARGUMENT_TYPE("T06", "argument {0} of '{1}' must be {2}, but is {3}"),
    RETURN_TYPE("T07", "function '{0}' returns {1}, but this value is {2}"),
    RETURN_MISSING_VALUE("T08", "'return' in function '{0}' needs a value of type {1}"),
    RETURN_UNEXPECTED_VALUE("T09", "function '{0}' has no result type, so its 'return' takes no value"),
    RETURN_OUTSIDE_FUNCTION("T10", "'return' is allowed only in a function; an effect ends after its last statement"),
    MISSING_RETURN("T11", "function '{0}' must return a value of type {1} on every path, but its end can be reached"),
    UNREACHABLE("T12", "this statement can never run: the one before it never completes"),
    NO_VALUE("T13", "'{0}' returns no value, so it cannot be used as one"),
    NOT_A_STATEMENT("T14", "this expression does nothing on its own; a statement is a call, an assignment, '++' or '--'"),
    NOT_ASSIGNABLE("T15", "cannot assign to {0}"),
    FLAG_READ_ONLY("T16", "'{0}' is a control flag: the controller writes it, a program only reads it"),
    SW_WHOLE_WRITE("T17", "'{0}' is a sharedsw variable: a robot writes its own slot, '{0}[pid] = ...'"),
    SW_FOREIGN_SLOT("T18", "'{0}[{1}]' is not this robot's slot: robot i writes only '{0}[i]', so index the write with its own id"),
    NOT_INDEXABLE("T19", "a value of type {0} cannot be indexed; only lists can"),
    INDEX_NOT_INT("T20", "an index must be Int, but is {0}"),
    NO_SUCH_FIELD("T21", "type {0} has no field '{1}' (an ItemPosition has x, y and z)"),
    NO_SUCH_METHOD("T22", "type {0} has no method '{1}' (a list has size(), add(v), remove(i) and clear())"),
    LOOP_BOUND("T23", "the {0} bound of 'for' must be Int, but is {1}"),
    FOREACH_NOT_LIST("T24", "'foreach' runs over a list, but this is {0}"),
    NO_BLOCKS("T25", "the program has no guarded-command blocks, so it never does anything", Severity.WARNING);

    private final String code;
    private final String template;
    private final Severity severity;

    DiagnosticCode(String code, String template) {
        this(code, template, Severity.ERROR);
    }

    DiagnosticCode(String code, String template, Severity severity) {
        this.code = code;
        this.template = template;
        this.severity = severity;
    }

    /** The stable short code, e.g. {@code N01}: the letter names the stage that reports it. */
    public String code() {
        return code;
    }

    /** The message with {@code {0}}, {@code {1}}, ... still in it. */
    public String template() {
        return template;
    }

    /** Error or warning. */
    public Severity severity() {
        return severity;
    }

    /** The message with its placeholders replaced by {@code args}, in order. */
    public String format(Object... args) {
        String text = template;
        for (int i = 0; i < args.length; i++) {
            text = text.replace("{" + i + "}", String.valueOf(args[i]));
        }
        return text;
    }
}
