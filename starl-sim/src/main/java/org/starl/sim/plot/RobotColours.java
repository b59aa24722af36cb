package org.starl.sim.plot;

import java.awt.Color;

/** One distinct, saturated colour per robot id, shared by the plots and the viewer. */
public final class RobotColours {
    private static final Color[] PALETTE = {
        new Color(0x1f77b4), new Color(0xd62728), new Color(0x2ca02c), new Color(0xff7f0e),
        new Color(0x9467bd), new Color(0x17becf), new Color(0xe377c2), new Color(0x8c564b),
    };

    private RobotColours() {
    }

    /** The colour of robot {@code id}. */
    public static Color of(int id) {
        if (id < PALETTE.length) {
            return PALETTE[id];
        }
        // Beyond the palette: hues around the wheel by the golden angle, so neighbours differ.
        float hue = (float) ((id * 0.618033988749895) % 1.0);
        return Color.getHSBColor(hue, 0.75f, 0.85f);
    }
}
