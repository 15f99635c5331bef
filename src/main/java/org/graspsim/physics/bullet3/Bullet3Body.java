package org.graspsim.physics.bullet3;

import com.jme3.bullet.objects.PhysicsRigidBody;
import com.jme3.math.Matrix3f;
import com.jme3.math.Vector3f;
import java.util.ArrayList;
import java.util.List;
import org.graspsim.core.math.Mat3;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.BodyLayout;
import org.graspsim.physics.PhysicsBody;

/**
 * A body on Bullet 3: one {@link PhysicsRigidBody}, its location at the centre of mass and its
 * rotation along the body frame's axes.
 */
final class Bullet3Body extends PhysicsBody {
    /** Bullet's activation state of a body taken out of the simulation. */
    private static final int DISABLE_SIMULATION = 5;

    private final PhysicsRigidBody rigidBody;
    private final Vector3f scratchVector = new Vector3f();
    private final Matrix3f scratchMatrix = new Matrix3f();

    /** torques applied since the last step, as given to Bullet (for state snapshots) */
    private final List<float[]> pendingTorques = new ArrayList<>();

    /**
     * The location (cm) and the rotation matrix (row by row) as of the last step, read once per
     * step: the divergence guard, the joints' angles and the sensors all ask for them, and each
     * read is a JNI call with a JNI call back per float.
     */
    private final float[] transform = new float[12];

    private boolean transformRead;

    /** the pose and velocities as of the last step, read once (each read is a JNI call) */
    private Pose cachedPose;

    private Vec3 cachedLinear;
    private Vec3 cachedAngular;

    /** a kinematic body's last move: from, to (Libbulletjme does not give its velocity) */
    private Pose movedFrom;

    private Pose movedTo;

    /** a kinematic body's velocity over its last move: cm/s, rad/s, world frame */
    private Vec3 kinematicLinear = Vec3.ZERO;

    private Vec3 kinematicAngular = Vec3.ZERO;

    Bullet3Body(BodyLayout layout, PhysicsRigidBody rigidBody) {
        super(layout);
        this.rigidBody = rigidBody;
    }

    /**
     * Places a kinematic body. When the pose's floats are those Bullet already holds (an arm
     * standing still) nothing is sent: Bullet would be given the same floats. A kinematic body's
     * transform changes only here and by a restore (Bullet's step does not integrate it), so its
     * floats stay cached across steps ({@link #stepped}) and the read for the move's velocity costs
     * no JNI call either. The velocity is computed exactly as before: from the floats Bullet held
     * to the pose given.
     */
    @Override
    protected void moveKinematic(Pose pose) {
        movedFrom = pose();
        movedTo = pose;
        Vector3f location = Jme.vector(pose.position());
        Matrix3f rotation = Jme.matrix(pose.rotation());
        if (holds(location, rotation)) {
            return;
        }
        rigidBody.setPhysicsLocation(location);
        rigidBody.setPhysicsRotation(rotation);
        stale();
    }

    /** Whether the cached transform is exactly these floats. */
    private boolean holds(Vector3f location, Matrix3f rotation) {
        float[] t = transform();
        if (Float.compare(t[0], location.x) != 0
                || Float.compare(t[1], location.y) != 0
                || Float.compare(t[2], location.z) != 0) {
            return false;
        }
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                if (Float.compare(t[3 + r * 3 + c], rotation.get(r, c)) != 0) {
                    return false;
                }
            }
        }
        return true;
    }

    /**
     * After a step: a dynamic body's cached pose and velocities are forgotten; a kinematic or
     * static body keeps its transform (Bullet's step does not move it).
     */
    void stepped() {
        if (isDynamic()) {
            stale();
        }
    }

    /** Forgets the cached pose and velocities (after a step, a move or a restore). */
    void stale() {
        transformRead = false;
        cachedPose = null;
        cachedLinear = null;
        cachedAngular = null;
    }

    /** The location and rotation matrix of the last step, read once ({@link #transform}). */
    private float[] transform() {
        float[] t = transform;
        if (!transformRead) {
            Vector3f v = rigidBody.getPhysicsLocation(scratchVector);
            Matrix3f m = rigidBody.getPhysicsRotationMatrix(scratchMatrix);
            t[0] = v.x;
            t[1] = v.y;
            t[2] = v.z;
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) {
                    t[3 + r * 3 + c] = m.get(r, c);
                }
            }
            transformRead = true;
        }
        return t;
    }

    @Override
    public boolean isFinite() {
        float[] t = transform();
        float sum = 0;
        for (float f : t) {
            sum += f * 0; // NaN for NaN and for an infinity
        }
        return sum == 0;
    }

    @Override
    public Pose pose() {
        Pose p = cachedPose;
        if (p == null) {
            float[] t = transform();
            Mat3 r = new Mat3(t[3], t[4], t[5], t[6], t[7], t[8], t[9], t[10], t[11]);
            p = new Pose(new Vec3(t[0], t[1], t[2]), Mat3.toQuat(r));
            cachedPose = p;
        }
        return p;
    }

    /** Kinematic bodies: the velocity of their last move; static bodies: zero. */
    @Override
    public Vec3 linearVelocity() {
        if (!rigidBody.isDynamic()) {
            return isKinematic() ? kinematicLinear : Vec3.ZERO;
        }
        Vec3 v = cachedLinear;
        if (v == null) {
            v = Jme.vec3(rigidBody.getLinearVelocity(scratchVector));
            cachedLinear = v;
        }
        return v;
    }

    /** Kinematic bodies: the velocity of their last move; static bodies: zero. */
    @Override
    public Vec3 angularVelocity() {
        if (!rigidBody.isDynamic()) {
            return isKinematic() ? kinematicAngular : Vec3.ZERO;
        }
        Vec3 v = cachedAngular;
        if (v == null) {
            v = Jme.vec3(rigidBody.getAngularVelocity(scratchVector));
            cachedAngular = v;
        }
        return v;
    }

    /**
     * Derives a kinematic body's velocity from its last move (after the step).
     *
     * @param dt the step, s
     */
    void kinematicStepDone(double dt) {
        if (movedFrom == null) {
            kinematicLinear = Vec3.ZERO;
            kinematicAngular = Vec3.ZERO;
            return;
        }
        kinematicLinear = movedTo.position().minus(movedFrom.position()).times(1 / dt);
        Quat turn = movedTo.rotation().times(movedFrom.rotation().inverse()).canonical();
        double angle = turn.angle();
        Vec3 axis = new Vec3(turn.x(), turn.y(), turn.z());
        kinematicAngular = axis.length() > 1e-12 ? axis.normalized().times(angle / dt) : Vec3.ZERO;
        movedFrom = null;
    }

    /** Sets a kinematic body's velocity of its last move (state restore). */
    void restoreKinematicVelocity(Vec3 linear, Vec3 angular) {
        kinematicLinear = linear;
        kinematicAngular = angular;
        movedFrom = null;
    }

    @Override
    public void setVelocities(Vec3 linear, Vec3 angular) {
        if (!rigidBody.isDynamic()) {
            return;
        }
        rigidBody.setLinearVelocity(Jme.vector(linear));
        rigidBody.setAngularVelocity(Jme.vector(angular));
        rigidBody.activate();
        stale();
    }

    @Override
    protected void applyTorque(Vec3 torque) {
        if (isDynamic()) {
            Vector3f t = Jme.vector(torque);
            rigidBody.applyTorque(t);
            pendingTorques.add(new float[] {t.x, t.y, t.z});
        }
    }

    /**
     * Also true once Bullet has taken the body out of the simulation: it does that (activation
     * state DISABLE_SIMULATION) when the body's swept bounding box grows beyond 10⁶ units, i.e.
     * when it would move about 10⁶ cm in one step, and the body then freezes where it was.
     */
    @Override
    protected boolean divergedBeyond(double bound) {
        Vec3 p = pose().position();
        boolean bad =
                !(Math.abs(p.x()) < bound && Math.abs(p.y()) < bound && Math.abs(p.z()) < bound);
        bad |= rigidBody.getActivationState() == DISABLE_SIMULATION;
        if (rigidBody.isDynamic()) {
            Vec3 v = linearVelocity();
            Vec3 w = angularVelocity();
            bad |=
                    !Double.isFinite(v.x())
                            || !Double.isFinite(v.y())
                            || !Double.isFinite(v.z())
                            || !Double.isFinite(w.x())
                            || !Double.isFinite(w.y())
                            || !Double.isFinite(w.z());
        }
        return bad;
    }

    /** Bullet cleared its forces at the end of the step. */
    void forcesCleared() {
        pendingTorques.clear();
    }

    /** The torques applied for the next step, in order (copies). */
    List<float[]> pendingTorques() {
        return pendingTorques.stream().map(float[]::clone).toList();
    }

    /** Replaces the torques for the next step (state restore). */
    void restorePendingTorques(List<float[]> torques) {
        if (!rigidBody.isDynamic()) {
            return;
        }
        rigidBody.clearForces();
        pendingTorques.clear();
        for (float[] t : torques) {
            rigidBody.applyTorque(new Vector3f(t[0], t[1], t[2]));
            pendingTorques.add(t.clone());
        }
    }

    PhysicsRigidBody rigidBody() {
        return rigidBody;
    }
}
