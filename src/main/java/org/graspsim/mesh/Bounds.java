package org.graspsim.mesh;

import org.graspsim.core.math.Vec3;

/**
 * An axis-aligned bounding box.
 *
 * @param min the lowest corner, in the mesh frame
 * @param max the highest corner, in the mesh frame
 */
public record Bounds(Vec3 min, Vec3 max) {
    /**
     * The edge lengths.
     *
     * @return max - min
     */
    public Vec3 size() {
        return max.minus(min);
    }

    /**
     * The centre.
     *
     * @return (min + max) / 2
     */
    public Vec3 centre() {
        return min.plus(max).times(0.5);
    }

    /**
     * The length of the diagonal, the scale every relative tolerance in this package refers to.
     *
     * @return |max - min|
     */
    public double diagonal() {
        return size().length();
    }
}
