package org.starl.sim.plot;

import java.awt.Color;

/**
 * The colours of the control flags, the same in the plots and the viewer's rings: amber
 * {@code active}, green {@code done}, red {@code failed}, grey for none; three hues far apart
 * (at least 60 CIE76 units), never shades of one colour.
 */
public final class FlagColours {
    /** {@code active}: a call is under way. */
    public static final Color ACTIVE = new Color(0xf0a000);
    /** {@code done}: the target was reached. */
    public static final Color DONE = new Color(0x00a040);
    /** {@code failed}: the call failed. */
    public static final Color FAILED = new Color(0xe00000);
    /** No flag set. */
    public static final Color IDLE = new Color(0x909090);

    private FlagColours() {
    }
}
