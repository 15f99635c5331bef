package org.graspsim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class RealTimePacerTest {
    private static final double DT = 0.002;
    private static final long MS = 1_000_000L;

    @Test
    void runsTheWholeTimestepsTheClockAdvancedAndCarriesTheRest() {
        RealTimePacer p = new RealTimePacer(50);
        assertEquals(0, p.stepsDue(0, DT), "the first wake only starts the clock");
        assertEquals(5, p.stepsDue(10 * MS, DT), "10 ms = 5 steps of 2 ms");
        assertEquals(1, p.stepsDue(13 * MS, DT), "3 ms: one step, 1 ms carried");
        assertEquals(1, p.stepsDue(14 * MS, DT), "the carried 1 ms and 1 more make a step");
        assertEquals(0, p.stepsDue(15 * MS, DT));
        assertEquals(1_000_000, p.nanosUntilNextStep(DT), "1 ms accumulated, 1 ms to go");
        assertEquals(0, p.droppedTime(), 1e-12);
    }

    @Test
    void capsTheStepsPerWakeAndDropsTheExcessInsteadOfCatchingUp() {
        RealTimePacer p = new RealTimePacer(10);
        p.restart(0);
        assertEquals(10, p.stepsDue(1000 * MS, DT), "a 1 s stall: at most 10 steps");
        assertEquals(1.0 - 10 * DT, p.droppedTime(), 1e-9);
        assertEquals(1, p.stepsDue(1002 * MS, DT), "afterwards: real time again, no backlog");
    }

    @Test
    void restartForgetsTimeAccumulatedWhilePaused() {
        RealTimePacer p = new RealTimePacer(50);
        p.restart(0);
        p.stepsDue(MS, DT); // 1 ms accumulated
        p.restart(500 * MS);
        assertEquals(0, p.stepsDue(501 * MS, DT), "the 1 ms before the pause is gone");
        assertEquals(1, p.stepsDue(502 * MS, DT));
    }

    @Test
    void followsATimestepChange() {
        RealTimePacer p = new RealTimePacer(50);
        p.restart(0);
        assertEquals(10, p.stepsDue(10 * MS, 0.001));
        assertEquals(2, p.stepsDue(20 * MS, 0.005));
    }
}
