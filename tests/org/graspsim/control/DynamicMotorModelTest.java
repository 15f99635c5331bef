package org.graspsim.control;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class DynamicMotorModelTest {
    @Test
    void frictionSubtractsTheAngleChangeTimesTheFactor() {
        DynamicMotorModel motor = new DynamicMotorModel(1, 1000, 0.2);
        double dt = 0.01;
        assertEquals(Math.toRadians(30), motor.targetVelocity(30, 10, dt), 1e-15, "no history");
        // angle rose 0.5° in 10 ms = 50 °/s: 30 - 0.2·50 = 20 °/s
        assertEquals(Math.toRadians(20), motor.targetVelocity(30, 10.5, dt), 1e-12);
        // the joint is pushed back: the friction term opposes it
        assertEquals(Math.toRadians(40), motor.targetVelocity(30, 10.0, dt), 1e-12);
    }

    @Test
    void velocityIsClampedAfterFrictionAndConvertedToRadians() {
        DynamicMotorModel motor = new DynamicMotorModel(1, 100, 0);
        assertEquals(Math.toRadians(100), motor.targetVelocity(500, 0, 0.01), 1e-15);
        assertEquals(Math.toRadians(-100), motor.targetVelocity(-500, 0, 0.01), 1e-15);
        assertEquals(Math.PI / 2, new DynamicMotorModel(1, 360, 0).targetVelocity(90, 0, 1), 1e-15);
    }

    @Test
    void stateRestoresThePreviousAngle() {
        DynamicMotorModel a = new DynamicMotorModel(1, 1000, 0.5);
        a.targetVelocity(0, 12.5, 0.01);
        DynamicMotorModel b = new DynamicMotorModel(1, 1000, 0.5);
        b.restore(a.state());
        assertEquals(a.targetVelocity(10, 13, 0.01), b.targetVelocity(10, 13, 0.01), 0.0);
        a.reset();
        assertEquals(Math.toRadians(10), a.targetVelocity(10, 50, 0.01), 1e-15);
    }
}
