package org.starl.lang.build;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.Map;
import org.starl.lang.gen.GeneratedJava;
import org.starl.lang.gen.LineMap;

/**
 * Makes a program's class files tell its StarL lines: every line number javac wrote (a Java
 * line of the generated source) becomes the StarL line that Java line came from, and the
 * class's source file becomes the {@code .starl} file. A stack trace through a program then
 * reads {@code at org.starl.apps.Boom.boomEffect(boom.starl:17)}, on a robot as in the
 * simulator, and the runtime names the line of a run-time error from it: nothing is looked
 * up while the program runs, and nothing is added to what it runs.
 *
 * <p>The line numbers are rewritten in place (a {@code LineNumberTable} keeps its size); the
 * file's name is a new constant at the end of the constant pool, which the {@code SourceFile}
 * attribute then names, so that nothing else in the class moves. A Java line that came from
 * no StarL line (code the generator made up) gets line 0, which the runtime passes over, and
 * so does a StarL line past 65,535, which 16 bits cannot hold. javac writes no line numbers
 * past Java line 65,535, so a larger source is compiled folded ({@link FoldedSource}).
 */
public final class StarlLineNumbers {
    private static final int MAX_CONSTANTS = 65_535;
    /** The largest line number a class file holds. */
    static final int MAX_LINE = 65_535;

    private StarlLineNumbers() {
    }

    /**
     * Compiles {@code java} with javac ({@link InMemoryJavac}; a large source {@link FoldedSource folded})
     * into class files that tell the StarL lines of {@code sourceFile}.
     */
    public static Map<String, byte[]> compile(GeneratedJava java, String sourceFile) {
        GeneratedJava input = FoldedSource.forJavac(java);
        return apply(InMemoryJavac.compile(input), input.starlLines(), sourceFile);
    }

    /**
     * {@code classes} (binary name to class file, the program class and its nested classes) with
     * their lines and source file rewritten; a new map in the same order.
     */
    static Map<String, byte[]> apply(Map<String, byte[]> classes, LineMap lines, String sourceFile) {
        Map<String, byte[]> rewritten = new LinkedHashMap<>();
        classes.forEach((name, bytes) -> rewritten.put(name, new Rewrite(bytes.clone(), lines).run(sourceFile)));
        return rewritten;
    }

    /** One pass over a class file, patching its copy. */
    private static final class Rewrite {
        private final byte[] bytes;
        private final LineMap lines;
        private int at;
        /** Where each constant's entry starts, by index; 0 for the second slot of a long or double. */
        private int[] constants;
        private int constantsEnd;
        /** The offset of the SourceFile attribute's constant index, or -1. */
        private int sourceFileIndexAt = -1;

        Rewrite(byte[] bytes, LineMap lines) {
            this.bytes = bytes;
            this.lines = lines;
        }

        byte[] run(String sourceFile) {
            if (u4(0) != 0xCAFEBABEL) {
                throw new IllegalArgumentException("not a class file");
            }
            at = 8;
            readConstants();
            at += 6; // access flags, this class, super class
            at += 2 + 2 * u2(at); // interfaces
            for (int kind = 0; kind < 2; kind++) { // fields, then methods
                int count = u2(at);
                at += 2;
                for (int i = 0; i < count; i++) {
                    at += 6; // access flags, name, descriptor
                    attributes(false);
                }
            }
            attributes(true);
            if (at != bytes.length) {
                throw new IllegalArgumentException("class file has " + (bytes.length - at) + " bytes past its end");
            }
            return withSourceFile(sourceFile);
        }

        private void readConstants() {
            int count = u2(at);
            at += 2;
            constants = new int[count];
            for (int i = 1; i < count; i++) {
                constants[i] = at;
                int tag = bytes[at] & 0xFF;
                at += 1 + switch (tag) {
                    case 1 -> 2 + u2(at + 1); // Utf8
                    case 3, 4, 9, 10, 11, 12, 17, 18 -> 4;
                    case 5, 6 -> 8;
                    case 7, 8, 16, 19, 20 -> 2;
                    case 15 -> 3;
                    default -> throw new IllegalArgumentException("unknown constant tag " + tag + " at " + at);
                };
                if (tag == 5 || tag == 6) {
                    i++; // a long or a double takes two slots
                }
            }
            constantsEnd = at;
        }

        /** Walks a table of attributes, rewriting the line numbers in Code attributes (and noting SourceFile in the class's). */
        private void attributes(boolean ofClass) {
            int count = u2(at);
            at += 2;
            for (int i = 0; i < count; i++) {
                int name = u2(at);
                long length = u4(at + 2);
                int body = at + 6;
                if (isUtf8(name, "Code")) {
                    code(body);
                } else if (ofClass && isUtf8(name, "SourceFile")) {
                    sourceFileIndexAt = body;
                }
                at = Math.toIntExact(body + length);
            }
        }

        private void code(int body) {
            int codeLength = Math.toIntExact(u4(body + 4));
            int p = body + 8 + codeLength;
            p += 2 + 8 * u2(p); // exception table
            int count = u2(p);
            p += 2;
            for (int i = 0; i < count; i++) {
                int name = u2(p);
                int length = Math.toIntExact(u4(p + 2));
                if (isUtf8(name, "LineNumberTable")) {
                    int entries = u2(p + 6);
                    for (int e = 0; e < entries; e++) {
                        int lineAt = p + 8 + 4 * e + 2;
                        int starl = lines.starlLine(u2(lineAt));
                        if (starl > MAX_LINE) {
                            starl = 0; // past what 16 bits hold: not named
                        }
                        bytes[lineAt] = (byte) (starl >>> 8);
                        bytes[lineAt + 1] = (byte) starl;
                    }
                }
                p += 6 + length;
            }
        }

        /** The class with a new Utf8 constant, {@code sourceFile}, named by its SourceFile attribute. */
        private byte[] withSourceFile(String sourceFile) {
            int count = constants.length;
            if (sourceFileIndexAt < 0 || count >= MAX_CONSTANTS) {
                // No SourceFile, or no room for a constant: the Java file's name stays.
                return bytes;
            }
            ByteArrayOutputStream name = new ByteArrayOutputStream();
            try (DataOutputStream out = new DataOutputStream(name)) {
                out.writeByte(1);
                out.writeUTF(sourceFile); // modified UTF-8, as class files hold it
            } catch (IOException e) {
                // Only a name of over 65,535 bytes, which no file has: keep javac's.
                return bytes;
            }
            bytes[sourceFileIndexAt] = (byte) (count >>> 8);
            bytes[sourceFileIndexAt + 1] = (byte) count;
            byte[] entry = name.toByteArray();
            byte[] out = new byte[bytes.length + entry.length];
            System.arraycopy(bytes, 0, out, 0, constantsEnd);
            System.arraycopy(entry, 0, out, constantsEnd, entry.length);
            System.arraycopy(bytes, constantsEnd, out, constantsEnd + entry.length, bytes.length - constantsEnd);
            out[8] = (byte) ((count + 1) >>> 8);
            out[9] = (byte) (count + 1);
            return out;
        }

        private boolean isUtf8(int index, String ascii) {
            if (index <= 0 || index >= constants.length || constants[index] == 0) {
                return false;
            }
            int entry = constants[index];
            if ((bytes[entry] & 0xFF) != 1 || u2(entry + 1) != ascii.length()) {
                return false;
            }
            byte[] expected = ascii.getBytes(StandardCharsets.US_ASCII);
            for (int i = 0; i < expected.length; i++) {
                if (bytes[entry + 3 + i] != expected[i]) {
                    return false;
                }
            }
            return true;
        }

        private int u2(int offset) {
            return ((bytes[offset] & 0xFF) << 8) | (bytes[offset + 1] & 0xFF);
        }

        private long u4(int offset) {
            return ((long) u2(offset) << 16) | u2(offset + 2);
        }
    }
}
