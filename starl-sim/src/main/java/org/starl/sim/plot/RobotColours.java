package org.starl.sim.plot;

import java.awt.Color;

/**
 * One colour per robot id, shared by the plots and the viewer: for the first ten robots a
 * qualitative palette (Tableau's ten, with black for its grey, which obstacles and idle robots
 * wear), any two at least 27 CIE76 units apart, so a reader tells them apart; beyond it, hues
 * around the wheel by the golden angle with saturation and brightness in steps of three, so that
 * robots of neighbouring ids differ clearly. Every colour stands out against white.
 */
public final class RobotColours {
    /** The palette of the first robots. */
    static final Color[] PALETTE = {
        new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c), new Color(0xff7f0e),
        new Color(0x9467bd), new Color(0x17becf), new Color(0xe377c2), new Color(0x8c564b),
        new Color(0xbcbd22), new Color(0x000000),
    };
    /** Saturation and brightness beyond the palette, in turn. */
    private static final float[][] STEPS = {{0.85f, 0.75f}, {0.6f, 0.9f}, {0.9f, 0.55f}};

    private RobotColours() {
    }

    /** The colour of robot {@code id}. */
    public static Color of(int id) {
        if (id >= 0 && id < PALETTE.length) {
            return PALETTE[id];
        }
        int k = Math.floorMod(id, STEPS.length);
        float hue = (float) ((Math.abs((long) id) * 0.618033988749895) % 1.0);
        return Color.getHSBColor(hue, STEPS[k][0], STEPS[k][1]);
    }
}
