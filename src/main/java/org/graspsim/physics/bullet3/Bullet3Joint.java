package org.graspsim.physics.bullet3;

import com.jme3.bullet.joints.HingeJoint;
import com.jme3.bullet.joints.New6Dof;
import com.jme3.bullet.joints.PhysicsJoint;
import com.jme3.bullet.joints.motors.MotorParam;
import com.jme3.bullet.joints.motors.RotationMotor;
import org.graspsim.core.math.Pose;
import org.graspsim.world.JointPlan;
import org.graspsim.world.JointType;
import org.graspsim.world.Limit;

/**
 * A joint on Bullet 3. Hinges are {@link HingeJoint}s (Bullet's btHingeConstraint on the joint
 * frames' origins and z axes) with their limits; a dynamic hinge's motor is a constraint of its own
 * (see {@code Bullet3Engine.motorConstraint}). Bullet's hinge angle is {@code offset − ours} (see
 * {@link Bullet3Engine#setHingeLimit}); limits a coupling moves get {@link
 * Bullet3Engine#MOVING_LIMIT_BIAS}, and such a range narrower than {@link #NARROW_RANGE} is given
 * as one angle. The motor's impulse bound is per step: the maximum torque times the step,
 * independent of the solver's iterations. Sliders and fixed joints are {@link
 * com.jme3.bullet.joints.New6Dof} constraints, ball joints point-to-point.
 */
final class Bullet3Joint extends org.graspsim.physics.PhysicsJoint {
    private final PhysicsJoint constraint;

    /**
     * A coupling's hinge range narrower than this is given to Bullet as one angle (its middle),
     * rad: 1e-4 rad, 0.006°.
     */
    static final double NARROW_RANGE = 1e-4;

    /** the hinge, null for other joints */
    private final HingeJoint hinge;

    /** the hinge's motor constraint, null for other joints and kinematic hinges */
    private final New6Dof motorConstraint;

    /** its rotation motor about the joint frames' z axis, null where there is none */
    private final RotationMotor motor;

    /** Bullet's hinge angle at our zero, rad */
    private final double offset;

    /** the motor's settings as last given to Bullet, so unchanged ones cost no JNI call */
    private boolean givenOn;

    private float givenVelocity = Float.NaN;
    private float givenTorque = Float.NaN;

    Bullet3Joint(
            JointPlan plan,
            Bullet3Body parent,
            Bullet3Body child,
            Pose frameInParent,
            Pose frameInChild,
            PhysicsJoint constraint,
            New6Dof motorConstraint,
            boolean kinematic,
            double offset) {
        super(plan, parent, child, frameInParent, frameInChild, kinematic);
        this.constraint = constraint;
        this.hinge =
                plan.type() == JointType.HINGE && constraint instanceof HingeJoint h ? h : null;
        this.motorConstraint = motorConstraint;
        this.motor = motorConstraint == null ? null : motorConstraint.getRotationMotor(2);
        this.offset = offset;
    }

    @Override
    protected boolean setMotor(boolean on, double targetVelocity, double maxTorque, double dt) {
        RotationMotor m = motor;
        if (m == null) {
            return false;
        }
        // the motor DOF's angle runs against ours (as Bullet's hinge angle); MaxMotorForce is a
        // torque (g·cm²/s²): Bullet bounds the row's impulse by it times the step
        float v = on ? (float) -targetVelocity : 0f;
        float torque = on ? (float) (maxTorque * INTERNAL_TORQUE_PER_NEWTON_METRE) : 0f;
        if (on != givenOn) {
            m.setMotorEnabled(on);
            givenOn = on;
        }
        if (on && Float.compare(v, givenVelocity) != 0) {
            m.set(MotorParam.TargetVelocity, v);
            givenVelocity = v;
        }
        if (on && Float.compare(torque, givenTorque) != 0) {
            m.set(MotorParam.MaxMotorForce, torque);
            givenTorque = torque;
        }
        // the bodies of a joint never sleep (Bullet3Engine), so no activation is needed
        return true;
    }

    @Override
    protected boolean applyLimits(double lower, double upper) {
        if (type() == JointType.SLIDER && constraint instanceof New6Dof s) {
            Bullet3Engine.setSliderLimit(s, lower, upper);
            return true;
        }
        HingeJoint h = hinge;
        if (h == null) {
            return false;
        }
        // limits other than the joint's own are a coupling's, moved every step
        Limit own = plan().limit().orElse(null);
        boolean isOwn =
                own != null
                        && lower == Math.toRadians(own.lower())
                        && upper == Math.toRadians(own.upper());
        double lo = lower;
        double hi = upper;
        if (!isOwn && hi - lo < NARROW_RANGE) {
            // btHingeConstraint solves one limit at a time, so a range this narrow (J1 at 0 with
            // J2 at 0: [0, J2]) has the joint pushed across it and back, one side per step; with
            // the moving limit's bias that threw MF's J1 20° in one step under 0.4 N·m. Coinciding
            // limits lock the hinge both ways in one unbounded row
            lo = (lo + hi) / 2;
            hi = lo;
        }
        Bullet3Engine.setHingeLimit(
                h,
                offset,
                lo,
                hi,
                isOwn ? Bullet3Engine.LIMIT_BIAS : Bullet3Engine.MOVING_LIMIT_BIAS);
        return true;
    }

    PhysicsJoint constraint() {
        return constraint;
    }

    /** The hinge's motor constraint, null where there is none. */
    New6Dof motorConstraint() {
        return motorConstraint;
    }
}
