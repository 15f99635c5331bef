package org.graspsim.physics;

import com.bulletphysics.collision.broadphase.DbvtBroadphase;
import com.bulletphysics.collision.dispatch.CollisionDispatcher;
import com.bulletphysics.collision.dispatch.DefaultCollisionConfiguration;
import com.bulletphysics.collision.narrowphase.ManifoldPoint;
import com.bulletphysics.collision.narrowphase.PersistentManifold;
import com.bulletphysics.dynamics.DiscreteDynamicsWorld;
import com.bulletphysics.dynamics.RigidBody;
import com.bulletphysics.dynamics.constraintsolver.SequentialImpulseConstraintSolver;
import com.bulletphysics.dynamics.constraintsolver.SolverMode;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import javax.vecmath.Vector3f;
import org.graspsim.core.Checks;
import org.graspsim.core.math.Vec3;

/**
 * A JBullet world built from an assembled world description. Owned by one thread: the first
 * thread that steps it; any other thread that steps it gets an {@link IllegalStateException}.
 *
 * <p>Each {@link #step(double)} runs exactly one internal JBullet step of the given length
 * ({@code stepSimulation(dt, 0)}), so our loop owns the fixed step (see jbullet-notes.md).
 */
public final class PhysicsWorld {
    private final DiscreteDynamicsWorld dynamics;
    private final CollisionDispatcher dispatcher;
    private final Map<String, PhysicsBody> bodies;
    private final Map<String, PhysicsJoint> joints;
    private final List<PhysicsJoint> kinematicOrder;
    private volatile Thread owner;
    private int iterations;
    /** wall time spent inside JBullet's stepSimulation, ns (for the benchmark's overhead) */
    private long bulletNanos;

    PhysicsWorld(DiscreteDynamicsWorld dynamics, CollisionDispatcher dispatcher,
            Map<String, PhysicsBody> bodies, Map<String, PhysicsJoint> joints, int iterations) {
        this.dynamics = dynamics;
        this.dispatcher = dispatcher;
        this.bodies = Collections.unmodifiableMap(new LinkedHashMap<>(bodies));
        this.joints = Collections.unmodifiableMap(new LinkedHashMap<>(joints));
        this.kinematicOrder = kinematicOrder(joints.values());
        setIterations(iterations);
        // a fixed solver order keeps runs bit-identical and snapshots exact
        dynamics.getSolverInfo().solverMode &= ~SolverMode.SOLVER_RANDMIZE_ORDER;
    }

    /**
     * Creates the JBullet objects that every world needs.
     *
     * @param gravity cm/s²
     * @return a new empty dynamics world and its dispatcher
     */
    static DiscreteDynamicsWorld newDynamicsWorld(Vec3 gravity, CollisionDispatcher[] dispatcherOut) {
        DefaultCollisionConfiguration config = new DefaultCollisionConfiguration();
        CollisionDispatcher dispatcher = new CollisionDispatcher(config);
        DiscreteDynamicsWorld w = new CanonicalDynamicsWorld(dispatcher, new DbvtBroadphase(),
                new SequentialImpulseConstraintSolver(), config);
        w.setGravity(Converter.toBullet(gravity));
        dispatcherOut[0] = dispatcher;
        return w;
    }

    /**
     * Runs one physics step.
     *
     * @param dt the step length in s (&gt; 0)
     */
    public void step(double dt) {
        checkThread();
        Checks.positive(dt, "dt");
        for (PhysicsJoint j : kinematicOrder) {
            j.child().moveKinematic(j.kinematicChildPose());
        }
        long t0 = System.nanoTime();
        dynamics.stepSimulation((float) dt, 0);
        bulletNanos += System.nanoTime() - t0;
        for (PhysicsBody b : bodies.values()) {
            b.forcesCleared();
        }
        for (PhysicsJoint j : joints.values()) {
            j.update();
        }
    }

    /**
     * Captures the complete state between two steps: bodies, joints and the contact cache
     * (thesis 4.1.7). Call it on the thread that owns the world.
     *
     * @return the state, exact (JBullet's floats as they are)
     */
    public PhysicsState captureState() {
        checkThread();
        return PhysicsStates.capture(this);
    }

    /**
     * Sets the complete state directly, without simulating towards it: bodies, joints, and the
     * contact cache. To rebuild the cache, one collision detection pass runs at the restored
     * poses (creating the broadphase pairs, collision algorithms and manifolds a world with
     * this history would have), then every manifold's points are replaced by the saved ones.
     *
     * @param state a state captured from a world built from the same description
     * @return what could not be restored exactly (saved manifolds with points that have no
     *     counterpart here), empty when everything was
     * @throws IllegalArgumentException if the state's bodies or joints are not this world's
     */
    public List<String> restoreState(PhysicsState state) {
        checkThread();
        return PhysicsStates.restore(this, state);
    }

    /** Kinematic joints ordered so that every parent body is placed before its children. */
    private static List<PhysicsJoint> kinematicOrder(java.util.Collection<PhysicsJoint> all) {
        List<PhysicsJoint> pending = new ArrayList<>();
        java.util.Set<String> kinematicChildren = new java.util.HashSet<>();
        for (PhysicsJoint j : all) {
            if (j.child().isKinematic()) {
                pending.add(j);
                kinematicChildren.add(j.child().name());
            }
        }
        List<PhysicsJoint> order = new ArrayList<>();
        java.util.Set<String> placed = new java.util.HashSet<>();
        while (!pending.isEmpty()) {
            boolean progress = false;
            for (var it = pending.iterator(); it.hasNext(); ) {
                PhysicsJoint j = it.next();
                String p = j.parent().name();
                if (!kinematicChildren.contains(p) || placed.contains(p)) {
                    order.add(j);
                    placed.add(j.child().name());
                    it.remove();
                    progress = true;
                }
            }
            if (!progress) {
                throw new IllegalStateException("kinematic joints form a loop: " + pending);
            }
        }
        return List.copyOf(order);
    }

    /**
     * Wall time spent inside JBullet's own stepping since the world was built.
     *
     * @return ns
     */
    public long bulletNanos() {
        return bulletNanos;
    }

    /**
     * Steps JBullet alone, without our joint bookkeeping (the benchmark's baseline).
     *
     * @param dt s
     */
    public void stepBare(double dt) {
        checkThread();
        dynamics.stepSimulation((float) dt, 0);
    }

    /**
     * Sets the constraint solver's iterations per step.
     *
     * @param n 1..1000
     */
    public void setIterations(int n) {
        Checks.inRange(n, 1, 1000, "iterations");
        dynamics.getSolverInfo().numIterations = n;
        iterations = n;
    }

    /**
     * The constraint solver's iterations per step.
     *
     * @return the count
     */
    public int iterations() {
        return iterations;
    }

    /**
     * All bodies by name, in creation order.
     *
     * @return the bodies
     */
    public Map<String, PhysicsBody> bodies() {
        return bodies;
    }

    /**
     * A body by name.
     *
     * @param name the full name
     * @return the body, if any
     */
    public Optional<PhysicsBody> body(String name) {
        return Optional.ofNullable(bodies.get(name));
    }

    /**
     * All joints by name, in creation order.
     *
     * @return the joints
     */
    public Map<String, PhysicsJoint> joints() {
        return joints;
    }

    /**
     * A joint by name.
     *
     * @param name the full name
     * @return the joint, if any
     */
    public Optional<PhysicsJoint> joint(String name) {
        return Optional.ofNullable(joints.get(name));
    }

    /**
     * The contact points of the last step.
     *
     * @return every point of every manifold between two named bodies
     */
    public List<Contact> contacts() {
        List<Contact> out = new ArrayList<>();
        Vector3f a = new Vector3f();
        Vector3f b = new Vector3f();
        Vector3f n = new Vector3f();
        int count = dispatcher.getNumManifolds();
        for (int i = 0; i < count; i++) {
            PersistentManifold m = dispatcher.getManifoldByIndexInternal(i);
            PhysicsBody ba = owner(m.getBody0());
            PhysicsBody bb = owner(m.getBody1());
            if (ba == null || bb == null) {
                continue;
            }
            for (int k = 0; k < m.getNumContacts(); k++) {
                ManifoldPoint p = m.getContactPoint(k);
                p.getPositionWorldOnA(a);
                p.getPositionWorldOnB(b);
                n.set(p.normalWorldOnB);
                out.add(new Contact(ba.name(), bb.name(), Converter.toVec3(a),
                        Converter.toVec3(b), Converter.toVec3(n), p.getDistance(),
                        p.appliedImpulse));
            }
        }
        return out;
    }

    /**
     * The friction coefficient the engine uses at contacts between two bodies: JBullet combines
     * the two materials' coefficients as their product, limited to 10 (its
     * {@code ManifoldResult.calculateCombinedFriction}); this is the value its manifold points
     * carry.
     *
     * @param bodyA a body's name
     * @param bodyB the other body's name
     * @return the combined coefficient (dimensionless)
     * @throws IllegalArgumentException for an unknown body
     */
    public double combinedFriction(String bodyA, String bodyB) {
        float product = knownBody(bodyA).rigidBody().getFriction()
                * knownBody(bodyB).rigidBody().getFriction();
        return Math.max(-10f, Math.min(10f, product));
    }

    private PhysicsBody knownBody(String name) {
        PhysicsBody b = bodies.get(name);
        if (b == null) {
            throw new IllegalArgumentException("no body '" + name + "' in the physics world");
        }
        return b;
    }

    /**
     * The bodies a body touches in the last step: those sharing a contact point with it whose
     * surfaces are at most {@code maxDistance} apart.
     *
     * @param body the body's name
     * @param maxDistance the largest separation that still counts, cm
     * @return the other bodies' names
     */
    public Set<String> touching(String body, double maxDistance) {
        Set<String> out = new HashSet<>();
        for (Contact c : contacts()) {
            if (c.distance() > maxDistance) {
                continue;
            }
            if (c.bodyA().equals(body)) {
                out.add(c.bodyB());
            } else if (c.bodyB().equals(body)) {
                out.add(c.bodyA());
            }
        }
        return out;
    }

    /**
     * The number of contact points of the last step, without building records.
     *
     * @return the count
     */
    public int contactCount() {
        int total = 0;
        int count = dispatcher.getNumManifolds();
        for (int i = 0; i < count; i++) {
            total += dispatcher.getManifoldByIndexInternal(i).getNumContacts();
        }
        return total;
    }

    /**
     * Finds a dynamic body whose state is no longer finite or that left the region
     * |x|, |y|, |z| &lt; bound.
     *
     * @param bound half the edge of the allowed region, cm
     * @return the first such body
     */
    public Optional<PhysicsBody> findDiverged(double bound) {
        Vector3f v = new Vector3f();
        for (PhysicsBody b : bodies.values()) {
            if (b.isStatic()) {
                continue;
            }
            RigidBody rb = b.rigidBody();
            rb.getCenterOfMassPosition(v);
            boolean bad = !(Math.abs(v.x) < bound && Math.abs(v.y) < bound && Math.abs(v.z) < bound);
            rb.getLinearVelocity(v);
            bad |= !Float.isFinite(v.x) || !Float.isFinite(v.y) || !Float.isFinite(v.z);
            rb.getAngularVelocity(v);
            bad |= !Float.isFinite(v.x) || !Float.isFinite(v.y) || !Float.isFinite(v.z);
            if (bad) {
                return Optional.of(b);
            }
        }
        return Optional.empty();
    }

    /**
     * Casts a ray and finds the nearest body it hits (for picking with the mouse).
     *
     * @param from the ray's start, world frame, cm
     * @param to the ray's end, world frame, cm
     * @return the nearest hit between the two points, if any
     */
    public Optional<RayHit> pick(Vec3 from, Vec3 to) {
        checkThread();
        Vector3f a = Converter.toBullet(from);
        Vector3f b = Converter.toBullet(to);
        com.bulletphysics.collision.dispatch.CollisionWorld.ClosestRayResultCallback hit =
                new com.bulletphysics.collision.dispatch.CollisionWorld.ClosestRayResultCallback(
                        a, b);
        dynamics.rayTest(a, b, hit);
        if (!hit.hasHit()) {
            return Optional.empty();
        }
        PhysicsBody body = owner(hit.collisionObject);
        if (body == null) {
            return Optional.empty();
        }
        Vec3 n = Converter.toVec3(hit.hitNormalWorld);
        return Optional.of(new RayHit(body.name(), Converter.toVec3(hit.hitPointWorld),
                n.length() > 0 ? n.normalized() : n, hit.closestHitFraction,
                !body.isStatic() && !body.isKinematic()));
    }

    private PhysicsBody owner(Object collisionObject) {
        Object user = ((com.bulletphysics.collision.dispatch.CollisionObject) collisionObject)
                .getUserPointer();
        return user instanceof PhysicsBody pb ? pb : null;
    }

    /**
     * Claims the world for the calling thread if no thread owns it yet; complains otherwise.
     *
     * @throws IllegalStateException when another thread owns the world
     */
    void checkThread() {
        Thread t = owner;
        if (t == null) {
            owner = Thread.currentThread();
        } else if (t != Thread.currentThread()) {
            throw new IllegalStateException("the physics world is owned by thread '"
                    + t.getName() + "' but was used from '"
                    + Thread.currentThread().getName() + "'; other threads send commands");
        }
    }

    DiscreteDynamicsWorld dynamics() {
        return dynamics;
    }

    CanonicalDynamicsWorld canonical() {
        return (CanonicalDynamicsWorld) dynamics;
    }

    PhysicsBody ownerOf(Object collisionObject) {
        return owner(collisionObject);
    }
}
