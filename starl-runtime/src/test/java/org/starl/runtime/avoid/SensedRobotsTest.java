package org.starl.runtime.avoid;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** {@link SensedRobots} keeps every robot added, in order, however many, until cleared. */
class SensedRobotsTest {

    @Test
    void aCrowdLargerThanTheFirstArraysIsKeptWholeAndInOrder() {
        SensedRobots sensed = new SensedRobots();
        for (int i = 0; i < 100; i++) {
            sensed.add(i, 10 * i, -i, 0.5 * i, 3 * i, 4 * i, 165);
        }
        assertThat(sensed.size()).isEqualTo(100);
        for (int k = 0; k < 100; k++) {
            assertThat(sensed.id(k)).isEqualTo(k);
            assertThat(sensed.xMm(k)).isEqualTo(10.0 * k);
            assertThat(sensed.yMm(k)).isEqualTo(-k);
            assertThat(sensed.zMm(k)).isEqualTo(0.5 * k);
            assertThat(sensed.planarSpeedMmPerS(k)).isEqualTo(5.0 * k);
            assertThat(sensed.radiusMm(k)).isEqualTo(165);
        }
    }

    @Test
    void clearingForgetsTheLastStepsRobots() {
        SensedRobots sensed = new SensedRobots();
        sensed.add(7, 1, 2, 0, 0, 0, 150);
        sensed.clear();
        assertThat(sensed.isEmpty()).isTrue();
        sensed.add(9, 3, 4, 0, 0, 0, 150);
        assertThat(sensed.size()).isEqualTo(1);
        assertThat(sensed.id(0)).isEqualTo(9);
        assertThat(sensed.xMm(0)).isEqualTo(3);
    }
}
