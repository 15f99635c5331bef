package org.graspsim.physics.bullet3;

import com.jme3.bullet.PhysicsSpace;
import com.jme3.bullet.collision.ManifoldPoints;
import com.jme3.bullet.collision.PersistentManifolds;
import com.jme3.bullet.collision.PhysicsCollisionObject;
import com.jme3.bullet.objects.PhysicsRigidBody;
import com.jme3.math.Matrix3f;
import com.jme3.math.Vector3f;
import org.graspsim.world.Material;

/**
 * Torsional (spinning) and rolling friction on Bullet 3 as an explicit angular impulse per contact
 * point after the step (issue 19), the law of JBullet's {@code physics.jbullet.TorsionalFriction}.
 *
 * <p>Why not Bullet's own spinning and rolling rows: Bullet caps a row's torque impulse at min(c·J,
 * c), c the coefficient and J the point's normal impulse, so the limit γ·J needs c = γ·J before the
 * solver has found J. Setting c from the point's impulse of the last step (as before) is exact only
 * while each point keeps its share of the load; on a disc standing on its rim points ({@link
 * org.graspsim.physics.DiscRim}) the statically indeterminate load moves between points from step
 * to step and the spin-down took 9 % too long.
 *
 * <p>The law, for every point of the step with normal impulse J &gt; 0 (g·cm/s), normal n (from B
 * to A) and the bodies' world inverse inertia tensors I⁻¹ (0 for static and kinematic bodies): the
 * relative angular velocity ω = ω_A − ω_B splits into spin s = ω·n and rolling part ω_t = ω − s·n;
 * for each part with unit axis u and rate r the angular impulse that would stop it, L = r /
 * (u·I_A⁻¹u + u·I_B⁻¹u), is clamped to |L| ≤ γ·J (γ = {@link Material#combinedTorsional} or {@link
 * Material#combinedRolling}, cm) and applied as ω_A −= I_A⁻¹u·L, ω_B += I_B⁻¹u·L, points in the
 * space's manifold order, each seeing the velocities the previous one left. It runs after Bullet's
 * step (integration included), so the braked velocity moves the bodies from the next step on: a lag
 * of one step (the angle error γ·N·dt²/I, 2.5e-5 rad for the test disc).
 */
final class TorsionalImpulse {
    private final Vector3f w = new Vector3f();
    private final Vector3f axis = new Vector3f();
    private final Vector3f ia = new Vector3f();
    private final Vector3f ib = new Vector3f();
    private final Vector3f n = new Vector3f();
    private final Vector3f tmp = new Vector3f();
    private final Matrix3f inv = new Matrix3f();

    /**
     * Applies the impulses of every contact point of the last step that has them.
     *
     * @param space the space, just stepped
     */
    void apply(PhysicsSpace space) {
        for (long m : space.listManifoldIds()) {
            PhysicsCollisionObject oa =
                    PhysicsCollisionObject.findInstance(PersistentManifolds.getBodyAId(m));
            PhysicsCollisionObject ob =
                    PhysicsCollisionObject.findInstance(PersistentManifolds.getBodyBId(m));
            Material a = material(oa);
            Material b = material(ob);
            if (a == null || b == null || (!a.hasTorque() && !b.hasTorque())) {
                continue;
            }
            PhysicsRigidBody ra = dynamic(oa);
            PhysicsRigidBody rb = dynamic(ob);
            if (ra == null && rb == null) {
                continue;
            }
            double spin = Material.combinedTorsional(a, b);
            double roll = Material.combinedRolling(a, b);
            int count = PersistentManifolds.countPoints(m);
            for (int i = 0; i < count; i++) {
                long p = PersistentManifolds.getPointId(m, i);
                float impulse = ManifoldPoints.getAppliedImpulse(p);
                if (!(impulse > 0)) {
                    continue;
                }
                ManifoldPoints.getNormalWorldOnB(p, n);
                if (spin > 0) {
                    relative(ra, rb);
                    axis.set(n);
                    brake(ra, rb, w.dot(n), (float) (spin * impulse));
                }
                if (roll > 0) {
                    relative(ra, rb);
                    float rate = w.dot(n);
                    axis.set(w).subtractLocal(n.x * rate, n.y * rate, n.z * rate);
                    float r = axis.length();
                    if (r > 0) {
                        axis.divideLocal(r);
                        brake(ra, rb, r, (float) (roll * impulse));
                    }
                }
            }
        }
    }

    private static Material material(PhysicsCollisionObject o) {
        return o != null && o.getUserObject() instanceof Bullet3Body b
                ? b.plan().prototype().material()
                : null;
    }

    /** The body if it is dynamic and awake, else null (it takes no impulse). */
    private static PhysicsRigidBody dynamic(PhysicsCollisionObject o) {
        return o instanceof PhysicsRigidBody rb && rb.isDynamic() && rb.isActive() ? rb : null;
    }

    /** w = ω_A − ω_B. */
    private void relative(PhysicsRigidBody ra, PhysicsRigidBody rb) {
        w.set(0, 0, 0);
        if (ra != null) {
            w.addLocal(ra.getAngularVelocity(tmp));
        }
        if (rb != null) {
            w.subtractLocal(rb.getAngularVelocity(tmp));
        }
    }

    /** Brakes the relative rotation rate about the unit axis by at most the angular impulse. */
    private void brake(PhysicsRigidBody ra, PhysicsRigidBody rb, float rate, float limit) {
        float k = 0;
        if (ra != null) {
            ra.getInverseInertiaWorld(inv).mult(axis, ia);
            k += ia.dot(axis);
        }
        if (rb != null) {
            rb.getInverseInertiaWorld(inv).mult(axis, ib);
            k += ib.dot(axis);
        }
        if (!(k > 0)) {
            return;
        }
        float impulse = Math.max(-limit, Math.min(limit, rate / k));
        if (ra != null) {
            ra.getAngularVelocity(tmp);
            tmp.subtractLocal(ia.x * impulse, ia.y * impulse, ia.z * impulse);
            ra.setAngularVelocity(tmp);
        }
        if (rb != null) {
            rb.getAngularVelocity(tmp);
            tmp.addLocal(ib.x * impulse, ib.y * impulse, ib.z * impulse);
            rb.setAngularVelocity(tmp);
        }
    }
}
