package org.starl.platforms.fakes.create;

import org.starl.platforms.irobotcreate.driver.OpenInterface;

/**
 * Frames the bytes a driver sends into whole Open Interface commands, by the argument count
 * of each opcode the interface defines, the way the robot does: a byte that is no opcode is
 * skipped and counted; Stream, Query List and Script take as many more bytes as their first
 * argument says, Song two per note. Each whole command goes to the {@link Handler}.
 */
final class OiCommandParser {
    /** Receives each whole command. */
    interface Handler {
        /**
         * Acts on the command in {@code command[0 .. length)}, {@code command[0]} its opcode.
         * The array is the parser's own and is reused for the next command.
         */
        void command(byte[] command, int length);
    }

    static final int SONG = 140;
    static final int SCRIPT = 152;

    private static final int VARIABLE = -1;
    private static final int[] FIXED_ARGUMENTS = argumentTable();

    private final Handler handler;
    private final byte[] command = new byte[3 + 2 * 255];
    private int commandLength;
    private int commandNeeds;
    private long bytesSkipped;

    OiCommandParser(Handler handler) {
        this.handler = handler;
    }

    /** Takes the next byte from the driver, {@code 0..255}. */
    void accept(int b) {
        if (commandLength == 0) {
            int needs = b < FIXED_ARGUMENTS.length ? FIXED_ARGUMENTS[b] : Integer.MIN_VALUE;
            if (needs == Integer.MIN_VALUE) {
                bytesSkipped++;
                return;
            }
            command[0] = (byte) b;
            commandLength = 1;
            commandNeeds = needs == VARIABLE ? 1 : needs;
        } else {
            command[commandLength++] = (byte) b;
            commandNeeds--;
            if (commandLength == 2) {
                commandNeeds += variablePart(command[0] & 0xff, b);
            }
        }
        if (commandNeeds == 0) {
            if ((command[0] & 0xff) == SONG && commandLength == 3 && command[2] != 0) {
                // The song's length is known only now: wait for its notes.
                commandNeeds = 2 * (command[2] & 0xff);
                return;
            }
            int length = commandLength;
            commandLength = 0;
            handler.command(command, length);
        }
    }

    /** Bytes skipped because they were no opcode. */
    long bytesSkipped() {
        return bytesSkipped;
    }

    /** Argument bytes after the first for the commands whose length their first argument gives. */
    private static int variablePart(int opcode, int first) {
        switch (opcode) {
            case OpenInterface.STREAM:
            case OpenInterface.QUERY_LIST:
            case SCRIPT:
                return first;
            case SONG: // number, length, then a note and a duration per note
                return 1;
            default:
                return 0;
        }
    }

    /**
     * Argument bytes of each opcode the Open Interface defines: a count, {@link #VARIABLE}
     * for those whose first argument gives the rest, {@link Integer#MIN_VALUE} for no opcode.
     */
    private static int[] argumentTable() {
        int[] table = new int[256];
        java.util.Arrays.fill(table, Integer.MIN_VALUE);
        table[OpenInterface.RESET] = 0;
        table[OpenInterface.START] = 0;
        table[OpenInterface.BAUD] = 1;
        table[130] = 0;
        table[OpenInterface.SAFE] = 0;
        table[OpenInterface.FULL] = 0;
        table[133] = 0; // power
        table[134] = 0; // spot
        table[135] = 0; // clean / cover
        table[136] = 0; // max / demo takes 1 on Create 1, but is rare; treated as Create 2's max
        table[OpenInterface.DRIVE] = 4;
        table[138] = 1; // motors / low side drivers
        table[139] = 3; // LEDs
        table[SONG] = VARIABLE;
        table[141] = 1; // play song
        table[OpenInterface.SENSORS] = 1;
        table[143] = 0; // seek dock / cover and dock
        table[144] = 3; // PWM motors / low side drivers
        table[OpenInterface.DRIVE_DIRECT] = 4;
        table[146] = 4; // drive PWM
        table[147] = 1; // digital outputs
        table[OpenInterface.STREAM] = VARIABLE;
        table[OpenInterface.QUERY_LIST] = VARIABLE;
        table[OpenInterface.PAUSE_RESUME_STREAM] = 1;
        table[151] = 1; // send IR
        table[SCRIPT] = VARIABLE;
        table[153] = 0; // play script
        table[154] = 0; // show script
        table[155] = 1; // wait time
        table[156] = 2; // wait distance
        table[157] = 2; // wait angle
        table[158] = 1; // wait event
        table[OpenInterface.STOP] = 0;
        return table;
    }
}
