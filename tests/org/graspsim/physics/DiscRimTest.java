package org.graspsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.graspsim.core.math.Vec3;
import org.graspsim.world.Shape;

/** The rim spheres of a disc lie inside it and touch its caps (issue 19). */
class DiscRimTest {
    @Property(tries = 200)
    void theSpheresLieInsideTheCylinderAndTouchItsCaps(
            @ForAll @DoubleRange(min = 0.05, max = 50) double radius,
            @ForAll @DoubleRange(min = 0.01, max = 0.5) double lengthPerRadius) {
        Shape.Cylinder c = new Shape.Cylinder(radius, radius * lengthPerRadius);
        DiscRim rim = DiscRim.of(c).orElseThrow();
        double r = rim.sphereRadius();
        double eps = 1e-9 * radius;
        assertEquals(2 * DiscRim.PER_CAP, rim.centres().size());
        for (Vec3 p : rim.centres()) {
            double fromAxis = Math.hypot(p.x(), p.z());
            // inside: the sphere reaches the side and the cap but not beyond
            assertTrue(fromAxis + r <= radius + eps, "side: " + p);
            assertTrue(Math.abs(p.y()) + r <= c.length() / 2 + eps, "cap: " + p);
            // touching the cap (its lowest or highest point is on the cap plane)
            assertEquals(c.length() / 2, Math.abs(p.y()) + r, eps, "on the cap: " + p);
            assertEquals(radius, fromAxis + r, eps, "on the side: " + p);
        }
    }

    @Property(tries = 100)
    void aTallerCylinderIsNoDisc(
            @ForAll @DoubleRange(min = 0.05, max = 50) double radius,
            @ForAll @DoubleRange(min = 0.51, max = 20) double lengthPerRadius) {
        assertTrue(DiscRim.of(new Shape.Cylinder(radius, radius * lengthPerRadius)).isEmpty());
    }
}
