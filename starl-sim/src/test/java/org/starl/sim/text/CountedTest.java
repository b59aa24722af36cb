package org.starl.sim.text;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class CountedTest {
    @Test
    void oneIsSingularEveryOtherCountPluralWithThousandsSeparated() {
        assertThat(Counted.of(1, "robot")).isEqualTo("1 robot");
        assertThat(Counted.of(0, "robot")).isEqualTo("0 robots");
        assertThat(Counted.of(2, "more robot")).isEqualTo("2 more robots");
        assertThat(Counted.of(1_992, "robot")).isEqualTo("1,992 robots");
        assertThat(Counted.of(1, "child", "children")).isEqualTo("1 child");
        assertThat(Counted.of(3, "child", "children")).isEqualTo("3 children");
    }
}
