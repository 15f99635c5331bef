package org.graspsim.physics.bullet3;

import com.jme3.bullet.collision.ManifoldPoints;
import com.jme3.bullet.collision.PhysicsCollisionObject;
import com.jme3.bullet.objects.PhysicsRigidBody;
import com.jme3.math.Vector3f;
import org.graspsim.physics.ContactFrictionRule;
import org.graspsim.world.Material;

/** The per-contact friction rule of {@link ContactMaterialSpace}, shared by its two spaces. */
final class ContactMaterials {
    private final Vector3f va = new Vector3f();
    private final Vector3f vb = new Vector3f();
    private final Vector3f pa = new Vector3f();
    private final Vector3f pb = new Vector3f();
    private final Vector3f n = new Vector3f();
    private final Vector3f scratch = new Vector3f();

    /** Sets one point's coefficients (Bullet's contact-processed callback). */
    void process(PhysicsCollisionObject a, PhysicsCollisionObject b, long point) {
        if (!(a.getUserObject() instanceof Bullet3Body ba)
                || !(b.getUserObject() instanceof Bullet3Body bb)) {
            return;
        }
        Material ma = ba.plan().prototype().material();
        Material mb = bb.plan().prototype().material();
        if (ma.hasKineticFriction() || mb.hasKineticFriction()) {
            ManifoldPoints.getPositionWorldOnA(point, pa);
            ManifoldPoints.getPositionWorldOnB(point, pb);
            ManifoldPoints.getNormalWorldOnB(point, n);
            velocityAt(ba, pa, va);
            velocityAt(bb, pb, vb);
            va.subtractLocal(vb);
            float normal = va.dot(n);
            float tangential2 = va.lengthSquared() - normal * normal;
            ManifoldPoints.setCombinedFriction(
                    point, (float) ContactFrictionRule.coefficient(ma, mb, tangential2));
        }
    }

    /** The velocity of a body's material point at a world position, cm/s. */
    private void velocityAt(Bullet3Body body, Vector3f point, Vector3f out) {
        PhysicsRigidBody rb = body.rigidBody();
        if (!rb.isDynamic()) {
            org.graspsim.core.math.Vec3 v = body.linearVelocity();
            org.graspsim.core.math.Vec3 w = body.angularVelocity();
            rb.getPhysicsLocation(scratch);
            point.subtract(scratch, scratch);
            out.set((float) v.x(), (float) v.y(), (float) v.z());
            out.addLocal(new Vector3f((float) w.x(), (float) w.y(), (float) w.z()).cross(scratch));
            return;
        }
        rb.getPhysicsLocation(scratch);
        point.subtract(scratch, scratch);
        rb.getAngularVelocity(out);
        out.crossLocal(scratch.x, scratch.y, scratch.z);
        out.addLocal(rb.getLinearVelocity(scratch));
    }
}
