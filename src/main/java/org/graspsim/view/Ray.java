package org.graspsim.view;

import org.graspsim.core.math.Vec3;

/**
 * A ray in the world.
 *
 * @param origin where it starts, world frame, cm
 * @param direction its direction, world frame, unit
 */
public record Ray(Vec3 origin, Vec3 direction) {
    /**
     * The point at a distance along the ray.
     *
     * @param distance cm
     * @return the point, world frame, cm
     */
    public Vec3 at(double distance) {
        return origin.plus(direction.times(distance));
    }
}
