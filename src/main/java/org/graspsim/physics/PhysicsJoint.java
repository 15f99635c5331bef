package org.graspsim.physics;

import com.bulletphysics.dynamics.constraintsolver.TypedConstraint;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Vec3;
import org.graspsim.world.JointPlan;
import org.graspsim.world.JointType;

/**
 * A joint of the physics world. Its frame has z along the joint axis; {@code frameInParent}
 * and {@code frameInChild} place that frame in the two bodies' body frames.
 *
 * <p>The hinge angle is computed from the two bodies' transforms with atan2 (JBullet's own
 * {@code getHingeAngle} uses a fast approximation up to about 4° off), and unwrapped after
 * every step so that it is continuous beyond ±180°.
 */
public final class PhysicsJoint {
    private final JointPlan plan;
    private final PhysicsBody parent;
    private final PhysicsBody child;
    private final Pose frameInParent;
    private final Pose frameInChild;
    private final TypedConstraint constraint;
    /** unwrapped hinge angle in radians, or slider position in cm, as of the last update */
    private double value;

    PhysicsJoint(JointPlan plan, PhysicsBody parent, PhysicsBody child, Pose frameInParent,
            Pose frameInChild, TypedConstraint constraint) {
        this.plan = plan;
        this.parent = parent;
        this.child = child;
        this.frameInParent = frameInParent;
        this.frameInChild = frameInChild;
        this.constraint = constraint;
        this.value = plan.type() == JointType.HINGE ? rawAngle() : position();
    }

    /**
     * The joint's full name.
     *
     * @return e.g. {@code hand/ff/J2}
     */
    public String name() {
        return plan.name();
    }

    /**
     * What the joint was made from.
     *
     * @return the assembly plan
     */
    public JointPlan plan() {
        return plan;
    }

    /**
     * The joint type.
     *
     * @return the type
     */
    public JointType type() {
        return plan.type();
    }

    /**
     * The parent body.
     *
     * @return the body at the parent's connector
     */
    public PhysicsBody parent() {
        return parent;
    }

    /**
     * The child body.
     *
     * @return the body at the child's connector
     */
    public PhysicsBody child() {
        return child;
    }

    /**
     * The joint frame in the world as the parent body carries it.
     *
     * @return the frame (z along the joint axis), cm
     */
    public Pose parentFrame() {
        return parent.pose().times(frameInParent);
    }

    /**
     * The joint frame in the world as the child body carries it.
     *
     * @return the frame (z along the joint axis), cm
     */
    public Pose childFrame() {
        return child.pose().times(frameInChild);
    }

    /**
     * The hinge angle (thesis 4.4.1, but signed and continuous): the child's rotation about the
     * joint axis relative to the parent, right-handed, unwrapped across ±180°.
     *
     * @return radians; 0 for other joint types
     */
    public double angle() {
        return plan.type() == JointType.HINGE ? value : 0;
    }

    /**
     * The slider position: the child frame's displacement along the axis, relative to the
     * parent frame.
     *
     * @return cm; 0 for other joint types
     */
    public double position() {
        if (plan.type() != JointType.SLIDER) {
            return 0;
        }
        Pose a = parentFrame();
        Vec3 d = childFrame().position().minus(a.position());
        return d.dot(a.transformVector(Vec3.Z));
    }

    /**
     * The relative angular velocity about the axis (hinges) in rad/s.
     *
     * @return the child's angular velocity minus the parent's, projected on the axis
     */
    public double angularVelocity() {
        Vec3 axis = parentFrame().transformVector(Vec3.Z);
        return child.angularVelocity().minus(parent.angularVelocity()).dot(axis);
    }

    /** Advances the unwrapped angle; called after every physics step. */
    void update() {
        if (plan.type() != JointType.HINGE) {
            return;
        }
        double raw = rawAngle();
        double turns = Math.rint((value - raw) / (2 * Math.PI));
        value = raw + turns * 2 * Math.PI;
    }

    /** Sets the unwrapped angle state (state restore). */
    void restoreAngle(double radians) {
        value = radians;
    }

    /** The hinge angle in (-pi, pi] by atan2 in the parent's joint frame. */
    private double rawAngle() {
        Pose a = parentFrame();
        Pose b = childFrame();
        Vec3 xa = a.transformVector(Vec3.X);
        Vec3 ya = a.transformVector(Vec3.Y);
        Vec3 xb = b.transformVector(Vec3.X);
        return Math.atan2(xb.dot(ya), xb.dot(xa));
    }

    TypedConstraint constraint() {
        return constraint;
    }
}
