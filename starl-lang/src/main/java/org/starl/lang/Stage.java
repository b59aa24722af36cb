package org.starl.lang;

/** The stages of the compiler, in the order they run. */
public enum Stage {
    /** Source text to AST: lexical and syntax errors. */
    PARSE("parse"),
    /** Names to declarations. */
    RESOLVE("resolve"),
    /** Types. */
    CHECK("check"),
    /** AST to Java source. */
    GENERATE("generate"),
    /** Java source to class files, with the JDK's compiler. */
    JAVAC("javac"),
    /** Class files to a jar. */
    JAR("jar");

    private final String label;

    Stage(String label) {
        this.label = label;
    }

    /** The stage's name as the command line reports it. */
    public String label() {
        return label;
    }
}
