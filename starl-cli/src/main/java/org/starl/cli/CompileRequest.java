package org.starl.cli;

import java.nio.file.Path;

/**
 * What {@code starl compile} is asked to do, as its command line says it.
 *
 * @param source   the program to compile
 * @param output   where to write the jar, or null for beside the source
 * @param emitJava where to write the generated Java too, or null for nowhere
 * @param debug    on an internal error, print the full stack trace
 */
record CompileRequest(Path source, Path output, Path emitJava, boolean debug) {
}
