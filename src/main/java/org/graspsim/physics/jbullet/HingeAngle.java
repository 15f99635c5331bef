package org.graspsim.physics.jbullet;

import com.bulletphysics.dynamics.RigidBody;
import com.bulletphysics.linearmath.Transform;
import javax.vecmath.Matrix3f;
import org.graspsim.core.math.Vec3;

/**
 * A hinge's angle read from its two bodies' world transforms without allocating (it is read
 * after every step for every hinge): with the joint frame's x and y axes fixed in the parent
 * body and its x axis fixed in the child body, the angle is
 * {@code atan2(x_child·y_parent, x_child·x_parent)}, all three axes turned into the world by
 * their bodies' rotations, in double precision.
 */
public final class HingeAngle {
    private final double[] parentX;
    private final double[] parentY;
    private final double[] childX;
    private final Transform parentPose = new Transform();
    private final Transform childPose = new Transform();

    /**
     * Fixes the axes.
     *
     * @param parentX the joint frame's x axis in the parent's body frame (unit)
     * @param parentY the joint frame's y axis in the parent's body frame (unit)
     * @param childX the joint frame's x axis in the child's body frame (unit)
     */
    public HingeAngle(Vec3 parentX, Vec3 parentY, Vec3 childX) {
        this.parentX = new double[] {parentX.x(), parentX.y(), parentX.z()};
        this.parentY = new double[] {parentY.x(), parentY.y(), parentY.z()};
        this.childX = new double[] {childX.x(), childX.y(), childX.z()};
    }

    /**
     * The angle at the bodies' present poses.
     *
     * @param parent the parent's rigid body
     * @param child the child's rigid body
     * @return rad, in (-pi, pi]
     */
    public double of(RigidBody parent, RigidBody child) {
        Matrix3f p = parent.getWorldTransform(parentPose).basis;
        Matrix3f c = child.getWorldTransform(childPose).basis;
        double[] a = parentX;
        double[] b = parentY;
        double[] x = childX;
        // the child's x axis in the world
        double wx = c.m00 * x[0] + c.m01 * x[1] + c.m02 * x[2];
        double wy = c.m10 * x[0] + c.m11 * x[1] + c.m12 * x[2];
        double wz = c.m20 * x[0] + c.m21 * x[1] + c.m22 * x[2];
        double cosine = wx * (p.m00 * a[0] + p.m01 * a[1] + p.m02 * a[2])
                + wy * (p.m10 * a[0] + p.m11 * a[1] + p.m12 * a[2])
                + wz * (p.m20 * a[0] + p.m21 * a[1] + p.m22 * a[2]);
        double sine = wx * (p.m00 * b[0] + p.m01 * b[1] + p.m02 * b[2])
                + wy * (p.m10 * b[0] + p.m11 * b[1] + p.m12 * b[2])
                + wz * (p.m20 * b[0] + p.m21 * b[1] + p.m22 * b[2]);
        return Math.atan2(sine, cosine);
    }
}
