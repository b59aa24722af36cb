package org.starl.cli.cyclefixture.first;

import org.starl.cli.cyclefixture.second.Second;

/** One half of a package cycle, for ArchitectureTest to show that its cycle rule catches one. */
public final class First {
    /** The other half. */
    public Second other() {
        return new Second();
    }
}
