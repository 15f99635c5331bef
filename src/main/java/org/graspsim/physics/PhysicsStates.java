package org.graspsim.physics;

import com.bulletphysics.collision.narrowphase.ManifoldPoint;
import com.bulletphysics.collision.narrowphase.PersistentManifold;
import com.bulletphysics.dynamics.RigidBody;
import com.bulletphysics.linearmath.Transform;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import javax.vecmath.Vector3f;

/** Capturing and restoring a {@link PhysicsWorld}'s exact state (thesis 4.1.7). */
final class PhysicsStates {
    private PhysicsStates() {}

    static PhysicsState capture(PhysicsWorld w) {
        List<PhysicsState.Body> bodies = new ArrayList<>();
        for (PhysicsBody b : w.bodies().values()) {
            bodies.add(body(b));
        }
        List<PhysicsState.Joint> joints = new ArrayList<>();
        for (PhysicsJoint j : w.joints().values()) {
            joints.add(j.state());
        }
        List<PhysicsState.Manifold> manifolds = new ArrayList<>();
        Map<String, Integer> ordinals = new HashMap<>();
        for (PersistentManifold m : w.canonical().canonicalManifolds()) {
            PhysicsBody a = w.ownerOf(m.getBody0());
            PhysicsBody b = w.ownerOf(m.getBody1());
            if (a == null || b == null) {
                continue;
            }
            int ordinal = ordinals.merge(a.name() + "\u0000" + b.name(), 1, Integer::sum) - 1;
            if (m.getNumContacts() == 0) {
                continue;
            }
            List<PhysicsState.Point> points = new ArrayList<>();
            for (int k = 0; k < m.getNumContacts(); k++) {
                points.add(point(m.getContactPoint(k)));
            }
            manifolds.add(new PhysicsState.Manifold(a.name(), b.name(), ordinal, points));
        }
        return new PhysicsState(bodies, joints, manifolds);
    }

    private static PhysicsState.Body body(PhysicsBody b) {
        RigidBody rb = b.rigidBody();
        Transform t = new Transform();
        Vector3f v = new Vector3f();
        float[] transform = floats(rb.getWorldTransform(t));
        float[] interpolation = floats(rb.getInterpolationWorldTransform(t));
        float[] velocity = new float[6];
        put(velocity, 0, rb.getLinearVelocity(v));
        put(velocity, 3, rb.getAngularVelocity(v));
        float[] interpolationVelocity = new float[6];
        put(interpolationVelocity, 0, rb.getInterpolationLinearVelocity(v));
        put(interpolationVelocity, 3, rb.getInterpolationAngularVelocity(v));
        return new PhysicsState.Body(b.name(), transform, interpolation, velocity,
                interpolationVelocity, b.pendingTorques(), rb.getActivationState(),
                rb.getDeactivationTime());
    }

    private static PhysicsState.Point point(ManifoldPoint p) {
        float[] f = new float[PhysicsState.POINT_FLOATS];
        put(f, 0, p.localPointA);
        put(f, 3, p.localPointB);
        put(f, 6, p.positionWorldOnB);
        put(f, 9, p.positionWorldOnA);
        put(f, 12, p.normalWorldOnB);
        f[15] = p.distance1;
        f[16] = p.combinedFriction;
        f[17] = p.combinedRestitution;
        f[18] = p.appliedImpulse;
        f[19] = p.appliedImpulseLateral1;
        f[20] = p.appliedImpulseLateral2;
        put(f, 21, p.lateralFrictionDir1);
        put(f, 24, p.lateralFrictionDir2);
        int[] i = {p.partId0, p.partId1, p.index0, p.index1, p.lifeTime,
            p.lateralFrictionInitialized ? 1 : 0};
        return new PhysicsState.Point(f, i);
    }

    static List<String> restore(PhysicsWorld w, PhysicsState s) {
        check("bodies", w.bodies().keySet(), s.bodies().stream().map(PhysicsState.Body::name)
                .toList());
        check("joints", w.joints().keySet(), s.joints().stream().map(PhysicsState.Joint::name)
                .toList());
        for (PhysicsState.Joint j : s.joints()) {
            w.joints().get(j.name()).restore(j);
        }
        for (PhysicsState.Body b : s.bodies()) {
            restore(w.bodies().get(b.name()), b);
        }
        return restoreContacts(w, s.manifolds());
    }

    private static void check(String what, Set<String> here, List<String> saved) {
        if (!here.equals(Set.copyOf(saved)) || here.size() != saved.size()) {
            List<String> missing = new ArrayList<>(saved);
            missing.removeAll(here);
            List<String> extra = new ArrayList<>(here);
            extra.removeAll(saved);
            throw new IllegalArgumentException("the state's " + what + " are not this world's:"
                    + (missing.isEmpty() ? "" : " not in the world: " + missing)
                    + (extra.isEmpty() ? "" : " not in the state: " + extra));
        }
    }

    private static void restore(PhysicsBody body, PhysicsState.Body s) {
        RigidBody rb = body.rigidBody();
        Transform t = transform(s.transform());
        if (!rb.isStaticObject()) { // JBullet asserts a static body is never given one
            rb.setLinearVelocity(vector(s.velocity(), 0));
            rb.setAngularVelocity(vector(s.velocity(), 3));
        }
        rb.setCenterOfMassTransform(t); // sets the transform, the inertia tensor in the world
        rb.setWorldTransform(t);
        rb.setInterpolationWorldTransform(transform(s.interpolationTransform()));
        rb.setInterpolationLinearVelocity(vector(s.interpolationVelocity(), 0));
        rb.setInterpolationAngularVelocity(vector(s.interpolationVelocity(), 3));
        if (rb.getMotionState() != null) {
            rb.getMotionState().setWorldTransform(t);
        }
        body.restorePendingTorques(s.pendingTorques());
        rb.forceActivationState(s.activation());
        rb.setDeactivationTime(s.deactivationTime());
    }

    /**
     * One collision pass creates the pairs, algorithms and manifolds; then every manifold's
     * points are replaced by the saved ones (none for manifolds that had none).
     */
    private static List<String> restoreContacts(PhysicsWorld w,
            List<PhysicsState.Manifold> saved) {
        CanonicalDynamicsWorld d = w.canonical();
        d.performDiscreteCollisionDetection();
        d.canonicalManifoldOrder();
        Map<String, PhysicsState.Manifold> byKey = new HashMap<>();
        for (PhysicsState.Manifold m : saved) {
            byKey.put(key(m.bodyA(), m.bodyB(), m.ordinal()), m);
        }
        Map<String, Integer> ordinals = new HashMap<>();
        ManifoldPoint scratch = new ManifoldPoint();
        for (PersistentManifold m : d.manifolds()) {
            PhysicsBody a = w.ownerOf(m.getBody0());
            PhysicsBody b = w.ownerOf(m.getBody1());
            m.clearManifold();
            if (a == null || b == null) {
                continue;
            }
            int ordinal = ordinals.merge(a.name() + "\u0000" + b.name(), 1, Integer::sum) - 1;
            PhysicsState.Manifold s = byKey.remove(key(a.name(), b.name(), ordinal));
            if (s == null) {
                continue;
            }
            for (PhysicsState.Point p : s.points()) {
                set(scratch, p);
                m.addManifoldPoint(scratch);
            }
        }
        List<String> lost = new ArrayList<>();
        for (PhysicsState.Manifold m : saved) {
            if (byKey.containsKey(key(m.bodyA(), m.bodyB(), m.ordinal()))) {
                lost.add(m.points().size() + " contact points of " + m.bodyA() + " / "
                        + m.bodyB() + " (manifold " + m.ordinal() + "): no such manifold after"
                        + " collision detection at the restored poses");
            }
        }
        return lost;
    }

    private static String key(String a, String b, int ordinal) {
        return a + "\u0000" + b + "\u0000" + ordinal;
    }

    private static void set(ManifoldPoint p, PhysicsState.Point s) {
        float[] f = s.floats();
        int[] i = s.ints();
        get(f, 0, p.localPointA);
        get(f, 3, p.localPointB);
        get(f, 6, p.positionWorldOnB);
        get(f, 9, p.positionWorldOnA);
        get(f, 12, p.normalWorldOnB);
        p.distance1 = f[15];
        p.combinedFriction = f[16];
        p.combinedRestitution = f[17];
        p.appliedImpulse = f[18];
        p.appliedImpulseLateral1 = f[19];
        p.appliedImpulseLateral2 = f[20];
        get(f, 21, p.lateralFrictionDir1);
        get(f, 24, p.lateralFrictionDir2);
        p.partId0 = i[0];
        p.partId1 = i[1];
        p.index0 = i[2];
        p.index1 = i[3];
        p.lifeTime = i[4];
        p.lateralFrictionInitialized = i[5] != 0;
        p.userPersistentData = null;
    }

    private static float[] floats(Transform t) {
        float[] f = new float[PhysicsState.TRANSFORM_FLOATS];
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                f[r * 3 + c] = t.basis.getElement(r, c);
            }
        }
        put(f, 9, t.origin);
        return f;
    }

    private static Transform transform(float[] f) {
        Transform t = new Transform();
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                t.basis.setElement(r, c, f[r * 3 + c]);
            }
        }
        get(f, 9, t.origin);
        return t;
    }

    private static void put(float[] f, int at, Vector3f v) {
        f[at] = v.x;
        f[at + 1] = v.y;
        f[at + 2] = v.z;
    }

    private static void get(float[] f, int at, Vector3f v) {
        v.set(f[at], f[at + 1], f[at + 2]);
    }

    private static Vector3f vector(float[] f, int at) {
        return new Vector3f(f[at], f[at + 1], f[at + 2]);
    }
}
