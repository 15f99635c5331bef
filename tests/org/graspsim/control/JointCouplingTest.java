package org.graspsim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.graspsim.world.Limit;
import org.junit.jupiter.api.Test;

class JointCouplingTest {
    private static void sweep(JointCoupling coupling, Limit j1, Limit j2) {
        for (double j0 = coupling.minJ0() - 20; j0 <= coupling.maxJ0() + 20; j0 += 0.25) {
            CoupledTargets t = coupling.split(j0);
            String at = coupling.splitRule() + " j0=" + j0 + " -> " + t;
            assertTrue(t.j1() <= t.j2(), "J1 <= J2 violated: " + at);
            assertTrue(t.j1() >= j1.lower() && t.j1() <= j1.upper(), "J1 limit: " + at);
            assertTrue(t.j2() >= j2.lower() && t.j2() <= j2.upper(), "J2 limit: " + at);
            double clamped = Math.max(coupling.minJ0(), Math.min(coupling.maxJ0(), j0));
            assertEquals(clamped, t.j0(), 1e-12, "J1 + J2 = J0: " + at);
        }
    }

    @Test
    void everySplitKeepsJ1AtMostJ2AndTheLimitsOverASweep() {
        Limit shadow = new Limit(0, 90);
        Limit wideJ1 = new Limit(-15, 90);
        Limit shortJ2 = new Limit(5, 60);
        for (J0Split split : J0Split.values()) {
            sweep(JointCoupling.shadowFinger(split), shadow, shadow);
            sweep(new JointCoupling(wideJ1, shortJ2, split), wideJ1, shortJ2);
            sweep(new JointCoupling(shortJ2, wideJ1, split), shortJ2, wideJ1);
        }
    }

    @Test
    void shadowFingerSpansZeroTo180() {
        JointCoupling coupling = JointCoupling.shadowFinger(J0Split.EVEN);
        assertEquals(0.0, coupling.minJ0());
        assertEquals(180.0, coupling.maxJ0());
    }

    @Test
    void evenSplitHalvesJ0LikeTheGloveMapping() {
        JointCoupling coupling = JointCoupling.shadowFinger(J0Split.EVEN);
        assertEquals(new CoupledTargets(35, 35), coupling.split(70));
        assertEquals(new CoupledTargets(90, 90), coupling.split(250), "clamped to 180");
        assertEquals(new CoupledTargets(0, 0), coupling.split(-5), "clamped to 0");
    }

    @Test
    void j2FirstFillsJ2ToItsLimitThenJ1() {
        JointCoupling coupling = JointCoupling.shadowFinger(J0Split.J2_FIRST);
        assertEquals(new CoupledTargets(0, 60), coupling.split(60));
        assertEquals(new CoupledTargets(0, 90), coupling.split(90));
        assertEquals(new CoupledTargets(30, 90), coupling.split(120));
    }

    @Test
    void evenSplitGivesTheRestToJ2WhenJ1IsAtItsLimit() {
        JointCoupling coupling =
                new JointCoupling(new Limit(0, 30), new Limit(0, 90), J0Split.EVEN);
        assertEquals(new CoupledTargets(30, 70), coupling.split(100));
    }

    @Test
    void rejectsLimitsThatAllowNoJ1BelowJ2() {
        IllegalArgumentException e =
                assertThrows(
                        IllegalArgumentException.class,
                        () -> new JointCoupling(new Limit(50, 90), new Limit(0, 40), J0Split.EVEN));
        assertEquals(
                "J1 <= J2 needs j1Limit.lower <= j2Limit.upper, were 50.0 and 40.0",
                e.getMessage());
    }

    @Test
    void ratioCouplingFollowsTheMasterLinearly() {
        RatioCoupling coupling = new RatioCoupling(0.5, 10);
        assertEquals(10.0, coupling.slaveTarget(0));
        assertEquals(55.0, coupling.slaveTarget(90));
        assertEquals(-5.0, new RatioCoupling(-1, 0).slaveTarget(5));
        assertThrows(IllegalArgumentException.class, () -> new RatioCoupling(Double.NaN, 0));
    }
}
