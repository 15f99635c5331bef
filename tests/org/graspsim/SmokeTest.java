package org.graspsim;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class SmokeTest {
    @Test
    void arithmetic() {
        assertEquals(2, 1 + 1);
    }
}
