package org.graspsim.physics;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.graspsim.core.math.Vec3;
import org.graspsim.world.Shape;

/**
 * The contact spheres of a disc's rim: a flat cylinder lying on a cap gets a full contact patch
 * every step on both engines (issue 19).
 *
 * <p>Why: both engines collide a cylinder with a box by GJK, which finds one point a step, and keep
 * older points in a persistent manifold only while they have not moved more than a small breaking
 * distance over the other surface (JBullet: 0.02 cm; Bullet 3: 0.02 times the shape's size). A disc
 * lying still collects four points over a few steps, but on a spinning disc the rim outruns that
 * distance (10 rad/s at 4 cm is 0.08 cm a 2 ms step), so it stands on one or two fresh points at a
 * time, tips, and wobbles, with or without friction.
 *
 * <p>What: a cylinder with radius &ge; {@link #MIN_RADIUS_PER_LENGTH} times its length (a disc)
 * becomes, on both engines, a compound of the cylinder and {@link #PER_CAP} small spheres inside
 * each cap's rim: sphere radius r = min(radius, length) / 4, centres at distance radius − r from
 * the axis and ±(length/2 − r) along it, evenly spaced (the first on the cylinder's x axis). Each
 * sphere lies inside the cylinder and touches its surface only at one point of the cap (at radius −
 * r from the axis) and one point of the side, so the body's outer surface, its mass and its inertia
 * (computed from the cylinder alone) are unchanged. Each sphere has its own contact manifold, whose
 * one point the engine finds afresh every step, so a disc lying on a cap stands on the points of
 * its rim that touch, however fast it spins. Taller cylinders (the shipped models' all are) are
 * built as before.
 *
 * @param sphereRadius cm
 * @param centres the spheres' centres in the cylinder's frame (axis y), cm
 */
public record DiscRim(double sphereRadius, List<Vec3> centres) {
    /** A cylinder is a disc when its radius is at least this many times its length. */
    public static final double MIN_RADIUS_PER_LENGTH = 2;

    /** Rim spheres on each cap. */
    public static final int PER_CAP = 8;

    /** The centres are copied. */
    public DiscRim {
        centres = List.copyOf(centres);
    }

    /**
     * The rim spheres of a cylinder, if it is a disc.
     *
     * @param c the cylinder (axis y)
     * @return the spheres, or empty for a cylinder that is not a disc
     */
    public static Optional<DiscRim> of(Shape.Cylinder c) {
        if (c.radius() < MIN_RADIUS_PER_LENGTH * c.length()) {
            return Optional.empty();
        }
        double r = Math.min(c.radius(), c.length()) / 4; // cm
        double ring = c.radius() - r; // cm
        double y = c.length() / 2 - r; // cm
        List<Vec3> centres = new ArrayList<>(2 * PER_CAP);
        for (double side : new double[] {-1, 1}) {
            for (int i = 0; i < PER_CAP; i++) {
                double phi = 2 * Math.PI * i / PER_CAP;
                centres.add(new Vec3(ring * Math.cos(phi), side * y, ring * Math.sin(phi)));
            }
        }
        return Optional.of(new DiscRim(r, centres));
    }
}
