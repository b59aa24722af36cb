package org.starl.cli.topcyclefixture.below;

import org.starl.cli.topcyclefixture.Top;

/** The subpackage's half of the cycle with {@link Top}. */
public final class Below {
    /** The top package's half. */
    public Top top() {
        return new Top();
    }
}
