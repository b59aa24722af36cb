package org.starl.sweep;

import java.util.List;

/**
 * The sweep's team axis: each team a name and the platforms its robots take in turn (robot
 * entry {@code i} of a scenario takes {@code platforms[i % size]}).
 */
record Teams(List<String> names, List<List<String>> platforms) {
    int size() {
        return names.size();
    }
}
