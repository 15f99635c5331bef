package org.graspsim.core.math;

/**
 * An immutable rigid transform: a rotation followed by a translation. Applied to a point p of the
 * child frame it gives {@code rotation.rotate(p) + position} in the parent frame.
 *
 * @param position the child frame's origin in the parent frame (cm in world descriptions)
 * @param rotation the child frame's orientation in the parent frame
 */
public record Pose(Vec3 position, Quat rotation) {
    /** The identity transform. */
    public static final Pose IDENTITY = new Pose(Vec3.ZERO, Quat.IDENTITY);

    /**
     * A pure translation.
     *
     * @param position the translation
     * @return the pose
     */
    public static Pose of(Vec3 position) {
        return new Pose(position, Quat.IDENTITY);
    }

    /**
     * Composition: {@code this * child}, the child pose expressed in this pose's parent frame.
     *
     * @param child a pose relative to this one
     * @return the child's pose in this pose's parent frame
     */
    public Pose times(Pose child) {
        return new Pose(transform(child.position), rotation.times(child.rotation).normalized());
    }

    /**
     * The inverse transform.
     *
     * @return the inverse
     */
    public Pose inverse() {
        Quat inv = rotation.inverse();
        return new Pose(inv.rotate(position).times(-1), inv);
    }

    /**
     * Maps a point from the child frame into the parent frame.
     *
     * @param p the point in the child frame
     * @return the point in the parent frame
     */
    public Vec3 transform(Vec3 p) {
        return rotation.rotate(p).plus(position);
    }

    /**
     * Maps a direction from the child frame into the parent frame (no translation).
     *
     * @param v the direction in the child frame
     * @return the direction in the parent frame
     */
    public Vec3 transformVector(Vec3 v) {
        return rotation.rotate(v);
    }
}
