package org.starl.cli.topcyclefixture;

import org.starl.cli.topcyclefixture.below.Below;

/**
 * A class at the top of a package that is in a cycle with its own subpackage, for
 * ArchitectureTest to show that its cycle rule sees the top package as a slice.
 */
public final class Top {
    /** The subpackage's half. */
    public Below below() {
        return new Below();
    }
}
