package org.graspsim.sensor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.graspsim.core.math.Vec3;
import org.junit.jupiter.api.Test;

class TactileSensorModelTest {
    /** A fingertip pad facing +y: a press pushes the body along -y. */
    private static final Vec3 PRESS = TactileMath.pressDirection(Vec3.Y);

    private static ContactSample press(Vec3 at, double newtons) {
        return new ContactSample(at, new Vec3(0, -1, 0), newtons);
    }

    @Test
    void pressDirectionIsOppositeToTheOutwardNormal() {
        assertEquals(new Vec3(0, -1, 0), PRESS);
        assertEquals(new Vec3(0, 0, -1), TactileMath.pressDirection(new Vec3(0, 0, 2.5)));
    }

    @Test
    void contactOutsideTheSphericalRegionIsIgnored() {
        TactileSensorModel sensor =
                new TactileSensorModel(
                        PRESS,
                        new SensitiveRegion.Sphere(new Vec3(0, 1, 0), 0.5),
                        Conditioning.IDENTITY);
        double value =
                sensor.update(
                        List.of(press(new Vec3(0, 1, 0.4), 2), press(new Vec3(0, 1, 0.6), 3)));
        assertEquals(2.0, value, 0.0, "only the contact 0.4 cm from the centre counts");
    }

    @Test
    void wholeBodyRegionCountsEveryContact() {
        TactileSensorModel sensor =
                new TactileSensorModel(PRESS, SensitiveRegion.WHOLE_BODY, Conditioning.IDENTITY);
        assertEquals(
                5.0,
                sensor.update(List.of(press(new Vec3(9, 9, 9), 2), press(Vec3.ZERO, 3))),
                1e-15);
    }

    @Test
    void forceAwayFromTheSensorDirectionAddsNothing() {
        TactileSensorModel sensor =
                new TactileSensorModel(PRESS, SensitiveRegion.WHOLE_BODY, Conditioning.IDENTITY);
        ContactSample fromInside = new ContactSample(Vec3.ZERO, Vec3.Y, 4);
        ContactSample sideways = new ContactSample(Vec3.ZERO, Vec3.X, 4);
        assertEquals(0.0, sensor.update(List.of(fromInside, sideways)), 0.0);
    }

    @Test
    void obliqueForceCountsWithTheCosineOfItsAngle() {
        TactileSensorModel sensor =
                new TactileSensorModel(PRESS, SensitiveRegion.WHOLE_BODY, Conditioning.IDENTITY);
        Vec3 at60Degrees = new Vec3(Math.sin(Math.PI / 3), -Math.cos(Math.PI / 3), 0);
        assertEquals(
                2 * 0.5,
                sensor.update(List.of(new ContactSample(Vec3.ZERO, at60Degrees, 2))),
                1e-12);
    }

    @Test
    void rawValueIsSmoothedScaledOffsetAndClamped() {
        Conditioning c = Conditioning.smoothed(0.5).withScaleOffset(10, -1).withRange(0, 40);
        TactileSensorModel sensor = new TactileSensorModel(PRESS, SensitiveRegion.WHOLE_BODY, c);
        List<ContactSample> one = List.of(press(Vec3.ZERO, 1));
        assertEquals(10 * 1 - 1, sensor.update(one), 1e-12);
        assertEquals(10 * 1.5 - 1, sensor.update(one), 1e-12);
        assertEquals(10 * 0.75 - 1, sensor.update(List.of()), 1e-12);
        sensor.update(List.of(press(Vec3.ZERO, 100)));
        assertEquals(40.0, sensor.value(), 0.0, "clamped");
        assertEquals(100.0, sensor.raw(), 0.0);
    }

    @Test
    void aHundredGramWeightOnFourContactsSumsToItsWeight() {
        double weight = 0.1 * 9.80665; // N
        TactileSensorModel sensor =
                new TactileSensorModel(PRESS, SensitiveRegion.WHOLE_BODY, Conditioning.IDENTITY);
        List<ContactSample> contacts =
                List.of(
                        press(new Vec3(1, 1, 1), weight / 4),
                        press(new Vec3(-1, 1, 1), weight / 4),
                        press(new Vec3(1, 1, -1), weight / 4),
                        press(new Vec3(-1, 1, -1), weight / 4));
        assertEquals(0.980665, sensor.update(contacts), 1e-12);
    }

    @Test
    void rejectsANonUnitNormal() {
        IllegalArgumentException e =
                assertThrows(
                        IllegalArgumentException.class,
                        () -> new ContactSample(Vec3.ZERO, new Vec3(0, 2, 0), 1));
        assertEquals(
                "normal must be a unit vector (length 1 within 1.0E-6), was 0.0 2.0 0.0 of length"
                        + " 2.0",
                e.getMessage());
        assertThrows(
                IllegalArgumentException.class, () -> new ContactSample(Vec3.ZERO, Vec3.Y, -1));
    }
}
