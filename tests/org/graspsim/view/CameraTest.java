package org.graspsim.view;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.graspsim.core.math.Vec3;
import org.graspsim.world.SimulationConfig;
import org.junit.jupiter.api.Test;

class CameraTest {
    private static final Vec3 EYE = new Vec3(0, 120, 90);
    private static final Vec3 TARGET = new Vec3(0, 72, 0);

    private static void assertNear(Vec3 expected, Vec3 actual, double tol) {
        assertTrue(expected.distance(actual) < tol, "expected " + expected + ", was " + actual);
    }

    @Test
    void theImageCentreLooksAtTheTargetAndProjectionInvertsTheRay() {
        Camera c = Camera.of(new SimulationConfig.Camera(EYE, TARGET));
        Ray centre = c.ray(400, 300, 800, 600);
        assertNear(c.forward(), centre.direction(), 1e-12);
        Vec3 pixel = c.project(TARGET, 800, 600).orElseThrow();
        assertEquals(400, pixel.x(), 1e-9);
        assertEquals(300, pixel.y(), 1e-9);
        assertEquals(EYE.distance(TARGET), pixel.z(), 1e-9);
        Ray r = c.ray(123.5, 456.5, 800, 600);
        Vec3 p = r.at(77);
        Vec3 back = c.project(p, 800, 600).orElseThrow();
        assertEquals(123.5, back.x(), 1e-9);
        assertEquals(456.5, back.y(), 1e-9);
        assertTrue(c.project(EYE.plus(c.forward().times(-5)), 800, 600).isEmpty(), "behind");
    }

    @Test
    void imageAxesAreRightAndDownWithYUpInTheWorld() {
        Camera c = new Camera(new Vec3(0, 0, 100), Vec3.ZERO);
        Vec3 right = c.project(new Vec3(10, 0, 0), 800, 600).orElseThrow();
        Vec3 up = c.project(new Vec3(0, 10, 0), 800, 600).orElseThrow();
        assertTrue(right.x() > 400 && Math.abs(right.y() - 300) < 1e-9, "+x appears right");
        assertTrue(up.y() < 300 && Math.abs(up.x() - 400) < 1e-9, "+y appears up");
        // 45 degree vertical field of view: at 100 cm, half the height is 100 tan 22.5 cm
        double halfHeight = 100 * Math.tan(Math.toRadians(22.5));
        Vec3 top = c.project(new Vec3(0, halfHeight, 0), 800, 600).orElseThrow();
        assertEquals(0, top.y(), 1e-9);
    }

    @Test
    void orbitKeepsTargetAndDistanceAndResetReturns() {
        Camera c = new Camera(EYE, TARGET);
        double d = c.distance();
        c.orbit(90, 0);
        assertEquals(d, c.distance(), 1e-9);
        assertNear(TARGET, c.target(), 1e-12);
        assertNear(new Vec3(90, 120, 0), c.eye(), 1e-9);
        c.orbit(0, 200);
        assertTrue(c.eye().y() > TARGET.y() + 0.99 * d, "pitch clamps below the pole");
        c.reset();
        assertNear(EYE, c.eye(), 1e-12);
        Camera side = new Camera(EYE, TARGET).turned(90);
        assertNear(new Vec3(90, 120, 0), side.eye(), 1e-9);
        side.orbit(10, 0);
        side.reset();
        assertNear(new Vec3(90, 120, 0), side.eye(), 1e-9);
    }

    @Test
    void panZoomAndFlyMoveAsNamed() {
        Camera c = new Camera(new Vec3(0, 0, 100), Vec3.ZERO);
        c.pan(0.5, 0);
        assertTrue(c.target().x() < 0, "scene moves right: the camera moves left");
        assertEquals(100, c.distance(), 1e-9);
        c = new Camera(new Vec3(0, 0, 100), Vec3.ZERO);
        c.zoom(0.5);
        assertNear(new Vec3(0, 0, 50), c.eye(), 1e-9);
        c.zoom(1e-6);
        assertEquals(2, c.distance(), 1e-9, "never closer than 2 cm");
        c = new Camera(new Vec3(0, 50, 100), Vec3.ZERO);
        c.fly(10, 0, 0);
        assertNear(new Vec3(0, 50, 90), c.eye(), 1e-9);
        c.fly(0, 5, 3);
        assertNear(new Vec3(5, 3, -10), c.target(), 1e-9);
    }

    @Test
    void imagePlaneDragKeepsTheDepth() {
        Camera c = new Camera(EYE, TARGET);
        Vec3 grabbed = new Vec3(-20, 74, 10);
        Vec3 px = c.project(grabbed, 800, 600).orElseThrow();
        Vec3 moved = c.onImagePlane(c.ray(px.x() + 100, px.y(), 800, 600), grabbed);
        assertEquals(0, moved.minus(grabbed).dot(c.forward()), 1e-9, "same depth");
        assertTrue(moved.minus(grabbed).dot(c.right()) > 5, "moved to the image's right");
        assertEquals(0, moved.minus(grabbed).dot(c.up()), 1e-9);
    }
}
