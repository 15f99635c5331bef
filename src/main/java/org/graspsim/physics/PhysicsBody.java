package org.graspsim.physics;

import com.bulletphysics.dynamics.RigidBody;
import com.bulletphysics.linearmath.Transform;
import javax.vecmath.Vector3f;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Vec3;
import org.graspsim.world.BodyPlan;

/**
 * A rigid body of the physics world. Its JBullet frame (the "body frame") sits at the centre of
 * mass, with axes along the principal axes of inertia (or, for a single primitive, along the
 * primitive's own axes).
 */
public final class PhysicsBody {
    private final BodyPlan plan;
    private final RigidBody rigidBody;
    private final BodyMass mass;
    private final Pose bodyFrameInPrototype;
    private final boolean kinematic;
    private final java.util.List<MeshInfo> meshes;
    private final Transform scratch = new Transform();
    private final Vector3f scratchVector = new Vector3f();
    /** torques applied since the last step, as given to JBullet (for state snapshots) */
    private final java.util.List<float[]> pendingTorques = new java.util.ArrayList<>();

    PhysicsBody(BodyPlan plan, RigidBody rigidBody, BodyMass mass, Pose bodyFrameInPrototype,
            boolean kinematic, java.util.List<MeshInfo> meshes) {
        this.plan = plan;
        this.kinematic = kinematic;
        this.meshes = java.util.List.copyOf(meshes);
        this.rigidBody = rigidBody;
        this.mass = mass;
        this.bodyFrameInPrototype = bodyFrameInPrototype;
    }

    /**
     * The body's full hierarchical name.
     *
     * @return e.g. {@code hand/ff/distal}
     */
    public String name() {
        return plan.name();
    }

    /**
     * What the body was made from.
     *
     * @return the assembly plan
     */
    public BodyPlan plan() {
        return plan;
    }

    /**
     * Whether the body is fixed in the world.
     *
     * @return true for static bodies
     */
    public boolean isStatic() {
        return plan.isStatic();
    }

    /**
     * What was made of the body's mesh geometry blocks, in declaration order.
     *
     * @return one entry per mesh block, empty for bodies made of primitives only
     */
    public java.util.List<MeshInfo> meshes() {
        return meshes;
    }

    /**
     * Whether the body is moved by forward kinematics (a kinematic chain, thesis 6.4.2): it
     * pushes dynamic bodies and is not pushed back.
     *
     * @return true for kinematic bodies
     */
    public boolean isKinematic() {
        return kinematic;
    }

    /**
     * Places a kinematic body for the next step (JBullet derives its velocity from the move).
     *
     * @param pose the body frame's new pose in the world
     */
    void moveKinematic(Pose pose) {
        rigidBody.getMotionState().setWorldTransform(Converter.toBullet(pose));
    }

    /**
     * Mass properties in the prototype frame (for a static body: as if it were dynamic, mass 0
     * when no masses were given).
     *
     * @return g, cm, g·cm²
     */
    public BodyMass massProperties() {
        return mass;
    }

    /**
     * The body frame (centre of mass, principal axes) relative to the prototype origin.
     *
     * @return the pose, cm
     */
    public Pose bodyFrameInPrototype() {
        return bodyFrameInPrototype;
    }

    /**
     * The body frame's pose in the world, read from the rigid body's world transform (not the
     * extrapolated motion state).
     *
     * @return the pose, cm
     */
    public Pose pose() {
        rigidBody.getWorldTransform(scratch);
        return Converter.toPose(scratch);
    }

    /**
     * Whether the body's world transform holds only finite numbers (a body that blew up does
     * not; its {@link #pose()} is then undefined).
     *
     * @return true when position and orientation are finite
     */
    public boolean isFinite() {
        rigidBody.getWorldTransform(scratch);
        javax.vecmath.Matrix3f m = scratch.basis;
        return Float.isFinite(scratch.origin.x) && Float.isFinite(scratch.origin.y)
                && Float.isFinite(scratch.origin.z) && Float.isFinite(m.m00 + m.m01 + m.m02
                        + m.m10 + m.m11 + m.m12 + m.m20 + m.m21 + m.m22);
    }

    /**
     * The prototype origin's pose in the world.
     *
     * @return the pose, cm
     */
    public Pose prototypePose() {
        return pose().times(bodyFrameInPrototype.inverse());
    }

    /**
     * The linear velocity of the centre of mass.
     *
     * @return cm/s, world frame
     */
    public Vec3 linearVelocity() {
        return Converter.toVec3(rigidBody.getLinearVelocity(scratchVector));
    }

    /**
     * The angular velocity.
     *
     * @return rad/s, world frame
     */
    public Vec3 angularVelocity() {
        return Converter.toVec3(rigidBody.getAngularVelocity(scratchVector));
    }

    /**
     * Sets the velocities directly (state loading, tests, dragging); wakes the body.
     *
     * @param linear centre-of-mass velocity, cm/s, world frame
     * @param angular rad/s, world frame
     */
    public void setVelocities(Vec3 linear, Vec3 angular) {
        rigidBody.setLinearVelocity(Converter.toBullet(linear));
        rigidBody.setAngularVelocity(Converter.toBullet(angular));
        rigidBody.activate();
    }

    /**
     * Applies a torque for the next step (cleared after it; static and kinematic bodies ignore it).
     *
     * @param torque g·cm²/s², world frame
     */
    void applyTorque(Vec3 torque) {
        if (!plan.isStatic() && !kinematic) {
            Vector3f t = Converter.toBullet(torque);
            rigidBody.applyTorque(t);
            pendingTorques.add(new float[] {t.x, t.y, t.z});
        }
    }

    /** JBullet cleared its forces at the end of a step. */
    void forcesCleared() {
        pendingTorques.clear();
    }

    /** The torques applied for the next step, in order (copies). */
    java.util.List<float[]> pendingTorques() {
        return pendingTorques.stream().map(float[]::clone).toList();
    }

    /** Replaces the torques for the next step (state restore). */
    void restorePendingTorques(java.util.List<float[]> torques) {
        rigidBody.clearForces();
        pendingTorques.clear();
        for (float[] t : torques) {
            rigidBody.applyTorque(new Vector3f(t[0], t[1], t[2]));
            pendingTorques.add(t.clone());
        }
    }

    RigidBody rigidBody() {
        return rigidBody;
    }
}
