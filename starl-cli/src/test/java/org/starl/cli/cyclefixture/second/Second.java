package org.starl.cli.cyclefixture.second;

import org.starl.cli.cyclefixture.first.First;

/** The other half of the package cycle of {@link First}. */
public final class Second {
    /** The first half. */
    public First other() {
        return new First();
    }
}
