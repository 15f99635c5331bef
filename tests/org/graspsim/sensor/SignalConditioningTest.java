package org.graspsim.sensor;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class SignalConditioningTest {
    @Test
    void literalSmoothingAddsTheNewValueToTheDecayedOldOne() {
        SignalConditioning s = new SignalConditioning(Conditioning.smoothed(0.9));
        assertEquals(1.0, s.apply(1), 0.0);
        assertEquals(0.9 + 2, s.apply(2), 1e-15);
        assertEquals(0.9 * 2.9 + 0, s.apply(0), 1e-15);
    }

    @Test
    void literalSmoothingHasASteadyStateGainOfOneOverOneMinusF() {
        SignalConditioning s = new SignalConditioning(Conditioning.smoothed(0.9));
        for (int i = 0; i < 2000; i++) {
            s.apply(0.5);
        }
        assertEquals(0.5 / (1 - 0.9), s.value(), 1e-9);
    }

    @Test
    void normalisedSmoothingHasGainOne() {
        SignalConditioning s =
                new SignalConditioning(Conditioning.smoothed(0.9).withNormalised(true));
        assertEquals(0.1, s.apply(1), 1e-15);
        for (int i = 0; i < 2000; i++) {
            s.apply(0.5);
        }
        assertEquals(0.5, s.value(), 1e-9);
    }

    @Test
    void scaleThenOffsetThenClamp() {
        Conditioning c = Conditioning.IDENTITY.withScaleOffset(2, -1).withRange(0, 5);
        SignalConditioning s = new SignalConditioning(c);
        assertEquals(0.0, s.value(), 0.0, "0·2 - 1 clamped to 0");
        assertEquals(0.0, s.apply(0.3), 0.0, "0.6 - 1 clamped up to 0");
        assertEquals(2.0, s.apply(1.5), 0.0);
        assertEquals(5.0, s.apply(10), 0.0, "19 clamped down to 5");
        assertEquals(10.0, s.smoothed(), 0.0);
    }

    @Test
    void measuringRangeInGramsForceReadsZeroBelowAndSaturatesAbove() {
        SignalConditioning s = new SignalConditioning(Conditioning.shadowPlannedTaxel(0));
        double gf = Conditioning.NEWTONS_PER_GRAM_FORCE;
        assertEquals(0.0, s.apply(9 * gf), 0.0, "below 10 gf");
        assertEquals(500 * gf, s.apply(500 * gf), 0.0);
        assertEquals(1000 * gf, s.apply(2000 * gf), 0.0, "saturates at 1000 gf");
        Conditioning clamp = Conditioning.IDENTITY.withRangeGramsForce(10, 1000);
        assertEquals(0.0980665, clamp.min(), 1e-15);
        assertEquals(9.80665, clamp.max(), 1e-12);
    }

    @Test
    void stateRestoresTheFilterBitExactly() {
        SignalConditioning a = new SignalConditioning(Conditioning.smoothed(0.7));
        a.apply(0.3);
        a.apply(1.1);
        SignalConditioning b = new SignalConditioning(Conditioning.smoothed(0.7));
        b.restore(a.state());
        assertEquals(a.value(), b.value(), 0.0);
        assertArrayEquals(a.state(), b.state());
        assertEquals(a.apply(0.4), b.apply(0.4), 0.0);
        a.reset();
        assertEquals(0.0, a.smoothed());
    }

    @Test
    void rejectsASmoothingFactorOfOneOrMore() {
        IllegalArgumentException e =
                assertThrows(IllegalArgumentException.class, () -> Conditioning.smoothed(1));
        assertEquals("smoothing must be in [0, 1), was 1.0", e.getMessage());
    }
}
