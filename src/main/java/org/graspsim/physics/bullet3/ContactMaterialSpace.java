package org.graspsim.physics.bullet3;

import com.jme3.bullet.PhysicsSpace;
import com.jme3.bullet.SolverType;
import com.jme3.bullet.collision.PhysicsCollisionObject;
import com.jme3.math.Vector3f;
import org.graspsim.world.Material;

/**
 * A Bullet 3 physics space that sets every contact point's friction from the two bodies' materials
 * (issue 19), in Bullet's contact-processed callback: after collision detection and before the
 * solver, every step, for every point of a pair of which at least one body needs it. Worlds whose
 * materials have one coefficient and no torsional or rolling friction never turn the callback on
 * ({@link #needed}) and step exactly as before.
 *
 * <ul>
 *   <li>Static and kinetic friction: the combined coefficient is μs·μs' while the tangential
 *       relative velocity at the point is below {@value
 *       org.graspsim.physics.ContactFrictionRule#SLIP_SPEED} cm/s, μk·μk' otherwise (the rule of
 *       JBullet's {@code SlipFriction}).
 *   <li>Torsional and rolling friction are not Bullet's rows but an explicit impulse after each
 *       step ({@link TorsionalImpulse}, from {@link Bullet3World}), in the same worlds.
 * </ul>
 */
final class ContactMaterialSpace extends PhysicsSpace {
    private final ContactMaterials rule = new ContactMaterials();

    ContactMaterialSpace(Vector3f min, Vector3f max, BroadphaseType broadphase, SolverType solver) {
        super(min, max, broadphase, solver);
    }

    /**
     * Tells whether any of the materials needs the per-contact rule.
     *
     * @param materials the bodies' materials
     * @return true when one has μk != μs, torsional or rolling friction
     */
    static boolean needed(Iterable<Material> materials) {
        for (Material m : materials) {
            if (m.hasKineticFriction() || m.hasTorque()) {
                return true;
            }
        }
        return false;
    }

    @Override
    public void onContactProcessed(PhysicsCollisionObject a, PhysicsCollisionObject b, long point) {
        rule.process(a, b, point);
    }

    /**
     * The same rule on a space with soft bodies (issue 19): Bullet's contact-processed callback
     * sees the rigid pairs' points (soft-rigid contacts are the soft body's own and take its kDF),
     * so a world with soft bodies and per-contact friction gets both.
     */
    static final class Soft extends com.jme3.bullet.PhysicsSoftSpace {
        private final ContactMaterials rule = new ContactMaterials();

        Soft(Vector3f min, Vector3f max, BroadphaseType broadphase) {
            super(min, max, broadphase);
        }

        @Override
        public void onContactProcessed(
                PhysicsCollisionObject a, PhysicsCollisionObject b, long point) {
            rule.process(a, b, point);
        }
    }
}
