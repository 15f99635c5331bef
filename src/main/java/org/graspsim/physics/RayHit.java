package org.graspsim.physics;

import org.graspsim.core.math.Vec3;

/**
 * The nearest body a ray hits ({@link PhysicsWorld#pick}).
 *
 * @param body the body's full name
 * @param point where the ray meets the body's collision shape, world frame, cm
 * @param normal the surface normal there, world frame, unit
 * @param fraction where along the ray, 0 at its start and 1 at its end
 * @param dynamic whether the body is dynamic (not static and not kinematic), so it can be dragged
 */
public record RayHit(String body, Vec3 point, Vec3 normal, double fraction, boolean dynamic) {}
