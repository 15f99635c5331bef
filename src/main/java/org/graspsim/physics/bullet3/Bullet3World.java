package org.graspsim.physics.bullet3;

import com.jme3.bullet.PhysicsSpace;
import com.jme3.bullet.collision.ManifoldPoints;
import com.jme3.bullet.collision.PersistentManifolds;
import com.jme3.bullet.collision.PhysicsCollisionObject;
import com.jme3.bullet.collision.PhysicsRayTestResult;
import com.jme3.bullet.joints.Point2PointJoint;
import com.jme3.bullet.objects.PhysicsRigidBody;
import com.jme3.math.Matrix3f;
import com.jme3.math.Vector3f;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.Contact;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.physics.PhysicsState;
import org.graspsim.physics.PhysicsWorld;
import org.graspsim.physics.RayHit;
import org.graspsim.world.PhysicsEngine;

/**
 * The physics world on native Bullet 3. Each step is exactly one Bullet step of the given length
 * ({@code update(dt, 0)}, with the contact-processed callback only for a {@link
 * ContactMaterialSpace}). The single-precision single-threaded build repeats its numbers bit for
 * bit (reference/libbulletjme.md, section 2); bodies are added in creation order and every list
 * here is ours, never Libbulletjme's (whose order follows native addresses).
 *
 * <p>State snapshots hold the bodies' transforms, velocities, pending torques, activation and the
 * joints; Bullet's persistent contact cache cannot be written back through Libbulletjme, so a
 * snapshot taken with bodies in contact continues from contacts found afresh (reported by {@link
 * #restoreState}).
 *
 * <p>Soft bodies (issue 19, {@link Bullet3SoftBody}) are bodies of the seam like the rigid ones;
 * their state holds every node's position and velocity, of which a restore sets the velocities
 * exactly and the shape only approximately (Libbulletjme has no per-node position setter), and says
 * so. Their contacts with rigid bodies are Bullet's soft-rigid node contacts, which are not in the
 * persistent manifolds and so not in {@link #contacts()}.
 */
final class Bullet3World extends PhysicsWorld {
    /** The drag constraint's error reduction per step (as on JBullet). */
    private static final float DRAG_TAU = 0.3f;

    /**
     * Floats of an informational contact point: positions on A and B, normal, distance, impulse.
     */
    private static final int POINT_FLOATS = 11;

    private final PhysicsSpace space;

    /** whether the space sets contact friction per point in Bullet's callback (issue 19) */
    private final boolean contactCallbacks;

    /** torsional and rolling friction (issue 19), in worlds with contact callbacks */
    private final TorsionalImpulse torsion = new TorsionalImpulse();

    private final List<Bullet3Body> bbodies;
    private final List<Bullet3Body> kinematic;

    /**
     * Our bodies' collision objects' native ids, sorted (contact manifolds name those), and the
     * bodies in the same order: a binary search per lookup, where a HashMap of Long keys put the
     * native addresses (equal low bits) into one tree bin and cost a tree search and boxing.
     */
    private final long[] nativeIds;

    private final Bullet3Body[] byNativeId;

    private final Vector3f scratch = new Vector3f();

    /** scratch vectors of the contact reads */
    private final Vector3f pointA = new Vector3f();

    private final Vector3f pointB = new Vector3f();
    private final Vector3f pointNormal = new Vector3f();

    /** the last step's length, s */
    private double lastStep = 1;

    /** the last step's contacts once read, null before */
    private List<Contact> contactsCache;

    /**
     * The last step's manifolds with points, once listed (null before): native id, our body A and
     * B, point count; every field is a primitive-returning JNI call, unlike a point's vectors.
     */
    private long[] manifoldIds;

    private Bullet3Body[] manifoldA;
    private Bullet3Body[] manifoldB;
    private int[] manifoldPoints;
    private int manifoldCount = -1;

    /** the soft bodies (issue 19), in creation order */
    private final List<Bullet3SoftBody> softBodies;

    Bullet3World(
            PhysicsSpace space,
            boolean contactCallbacks,
            Map<String, PhysicsBody> all,
            Map<String, Bullet3Body> bodies,
            Map<String, Bullet3SoftBody> softBodies,
            Map<String, Bullet3Joint> joints) {
        super(PhysicsEngine.BULLET3, all, joints);
        this.space = space;
        this.contactCallbacks = contactCallbacks;
        this.softBodies = List.copyOf(softBodies.values());
        this.bbodies = List.copyOf(bodies.values());
        this.kinematic = bbodies.stream().filter(Bullet3Body::isKinematic).toList();
        List<Bullet3Body> sorted = new ArrayList<>(bbodies);
        sorted.sort(java.util.Comparator.comparingLong(b -> b.rigidBody().nativeId()));
        this.nativeIds = sorted.stream().mapToLong(b -> b.rigidBody().nativeId()).toArray();
        this.byNativeId = sorted.toArray(new Bullet3Body[0]);
    }

    @Override
    protected void stepEngine(double dt) {
        for (Bullet3SoftBody b : softBodies) {
            b.applyGas();
        }
        // contact-processed callbacks only for ContactMaterialSpace (issue 19's friction)
        space.update((float) dt, 0, false, contactCallbacks, false);
        if (contactCallbacks) {
            torsion.apply(space); // torsional and rolling friction (issue 19), after the step
        }
        lastStep = dt;
    }

    @Override
    protected void afterStep() {
        contactsCache = null;
        manifoldCount = -1;
        for (Bullet3Body b : bbodies) {
            b.forcesCleared();
            b.stepped();
        }
        for (Bullet3Body b : kinematic) {
            b.kinematicStepDone(lastStep);
        }
        for (Bullet3SoftBody b : softBodies) {
            b.stale();
        }
    }

    @Override
    protected void applyIterations(int n) {
        space.getSolverInfo().setNumIterations(n);
    }

    // ---- contacts ----------------------------------------------------------------------------

    /** The last step's contacts, read once (every accessor is a JNI call). */
    @Override
    public List<Contact> contacts() {
        List<Contact> c = contactsCache;
        if (c == null) {
            c = List.copyOf(readContacts());
            contactsCache = c;
        }
        return c;
    }

    private List<Contact> readContacts() {
        listManifolds();
        List<Contact> out = new ArrayList<>();
        for (int i = 0; i < manifoldCount; i++) {
            readPoints(i, out);
        }
        return out;
    }

    /**
     * Only this body's manifolds become records (the tactile sensors ask after every step): the
     * manifold list names both bodies through primitive JNI calls, and only the points of this
     * body's manifolds are read (three vectors each, every one a JNI call with a call back into
     * Java). Same points in the same order as {@link #contacts()}.
     */
    @Override
    public List<Contact> contactsOf(String body) {
        if (contactsCache != null) {
            return super.contactsOf(body);
        }
        if (!(bodies().get(body) instanceof Bullet3Body target)) {
            return List.of();
        }
        listManifolds();
        List<Contact> out = null;
        for (int i = 0; i < manifoldCount; i++) {
            if (manifoldA[i] == target || manifoldB[i] == target) {
                if (out == null) {
                    out = new ArrayList<>();
                }
                readPoints(i, out);
            }
        }
        return out == null ? List.of() : out;
    }

    /** Lists the last step's manifolds that have points between two of our bodies, once. */
    private void listManifolds() {
        if (manifoldCount >= 0) {
            return;
        }
        long[] ids = space.listManifoldIds();
        if (manifoldIds == null || manifoldIds.length < ids.length) {
            int n = Math.max(ids.length, 16);
            manifoldIds = new long[n];
            manifoldA = new Bullet3Body[n];
            manifoldB = new Bullet3Body[n];
            manifoldPoints = new int[n];
        }
        int k = 0;
        for (long m : ids) {
            int count = PersistentManifolds.countPoints(m);
            if (count == 0) {
                continue;
            }
            Bullet3Body ba = owner(PersistentManifolds.getBodyAId(m));
            Bullet3Body bb = owner(PersistentManifolds.getBodyBId(m));
            if (ba == null || bb == null) {
                continue;
            }
            manifoldIds[k] = m;
            manifoldA[k] = ba;
            manifoldB[k] = bb;
            manifoldPoints[k] = count;
            k++;
        }
        manifoldCount = k;
    }

    /** Reads manifold i's points into out. */
    private void readPoints(int i, List<Contact> out) {
        long m = manifoldIds[i];
        Bullet3Body ba = manifoldA[i];
        Bullet3Body bb = manifoldB[i];
        Vector3f a = pointA;
        Vector3f b = pointB;
        Vector3f n = pointNormal;
        for (int k = 0; k < manifoldPoints[i]; k++) {
            long p = PersistentManifolds.getPointId(m, k);
            ManifoldPoints.getPositionWorldOnA(p, a);
            ManifoldPoints.getPositionWorldOnB(p, b);
            ManifoldPoints.getNormalWorldOnB(p, n);
            out.add(
                    new Contact(
                            ba.name(),
                            bb.name(),
                            Jme.vec3(a),
                            Jme.vec3(b),
                            Jme.vec3(n),
                            ManifoldPoints.getDistance1(p),
                            ManifoldPoints.getAppliedImpulse(p)));
        }
    }

    @Override
    public int contactCount() {
        int total = 0;
        for (long m : space.listManifoldIds()) {
            total += PersistentManifolds.countPoints(m);
        }
        return total;
    }

    @Override
    protected List<Contact> contactsNow() {
        // Libbulletjme cannot refresh the manifolds without a step: a contact test per body
        List<Contact> out = new ArrayList<>();
        java.util.Set<Long> seen = new java.util.HashSet<>();
        for (PhysicsCollisionObject o : space.getPcoList()) {
            space.contactTest(
                    o,
                    event -> {
                        Bullet3Body ba = owner(event.getObjectA().nativeId());
                        Bullet3Body bb = owner(event.getObjectB().nativeId());
                        if (ba == null || bb == null || !seen.add(event.nativeId())) {
                            return;
                        }
                        Vector3f a = event.getPositionWorldOnA(null);
                        Vector3f b = event.getPositionWorldOnB(null);
                        Vector3f n = event.getNormalWorldOnB(null);
                        out.add(
                                new Contact(
                                        ba.name(),
                                        bb.name(),
                                        Jme.vec3(a),
                                        Jme.vec3(b),
                                        Jme.vec3(n),
                                        event.getDistance1(),
                                        event.getAppliedImpulse()));
                    });
        }
        return out;
    }

    private Bullet3Body owner(long collisionObjectId) {
        int i = java.util.Arrays.binarySearch(nativeIds, collisionObjectId);
        return i >= 0 ? byNativeId[i] : null;
    }

    // ---- picking -----------------------------------------------------------------------------

    @Override
    protected Optional<RayHit> castRay(Vec3 from, Vec3 to) {
        List<PhysicsRayTestResult> hits = space.rayTest(Jme.vector(from), Jme.vector(to));
        PhysicsRayTestResult best = null;
        for (PhysicsRayTestResult r : hits) {
            if (r.getCollisionObject().getUserObject() instanceof Bullet3Body
                    && (best == null || r.getHitFraction() < best.getHitFraction())) {
                best = r;
            }
        }
        if (best == null) {
            return Optional.empty();
        }
        Bullet3Body body = (Bullet3Body) best.getCollisionObject().getUserObject();
        double f = best.getHitFraction();
        Vec3 point = from.plus(to.minus(from).times(f));
        Vec3 n = Jme.vec3(best.getHitNormalLocal(new Vector3f()));
        return Optional.of(
                new RayHit(
                        body.name(),
                        point,
                        n.length() > 0 ? n.normalized() : n,
                        f,
                        body.isDynamic()));
    }

    @Override
    protected DragConstraint addDrag(PhysicsBody body, Vec3 pivotInBody, Vec3 target) {
        PhysicsRigidBody rb = ((Bullet3Body) body).rigidBody();
        Point2PointJoint c = new Point2PointJoint(rb, Jme.vector(pivotInBody));
        c.setPivotInB(Jme.vector(target));
        c.setTau(DRAG_TAU);
        rb.setEnableSleep(false);
        rb.activate();
        space.addJoint(c);
        return new DragConstraint() {
            @Override
            public void moveTo(Vec3 point) {
                c.setPivotInB(Jme.vector(point));
                rb.activate();
            }

            @Override
            public void release() {
                space.removeJoint(c);
                c.destroy();
                rb.activate();
            }
        };
    }

    // ---- state -------------------------------------------------------------------------------

    @Override
    protected PhysicsState capture() {
        List<PhysicsState.Body> bodies = new ArrayList<>();
        Matrix3f m = new Matrix3f();
        for (Bullet3Body b : bbodies) {
            PhysicsRigidBody rb = b.rigidBody();
            float[] t = new float[PhysicsState.TRANSFORM_FLOATS];
            rb.getPhysicsRotationMatrix(m);
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) {
                    t[r * 3 + c] = m.get(r, c);
                }
            }
            put(t, 9, rb.getPhysicsLocation(scratch));
            float[] v = new float[PhysicsState.VELOCITY_FLOATS];
            if (rb.isDynamic()) {
                put(v, 0, rb.getLinearVelocity(scratch));
                put(v, 3, rb.getAngularVelocity(scratch));
            } else if (b.isKinematic()) {
                put(v, 0, b.linearVelocity());
                put(v, 3, b.angularVelocity());
            }
            bodies.add(
                    new PhysicsState.Body(
                            b.name(),
                            t,
                            v,
                            b.pendingTorques(),
                            new float[] {rb.getDeactivationTime()},
                            new int[] {rb.getActivationState()}));
        }
        for (Bullet3SoftBody b : softBodies) {
            bodies.add(softState(b));
        }
        return new PhysicsState(
                PhysicsEngine.BULLET3, bodies, jointStatesForCapture(), contactCache());
    }

    /**
     * A soft body's state (issue 19): the centre and start orientation as its transform, the mean
     * and rigid-motion velocities, and as engine floats every node's position then every node's
     * velocity (3·n each, world frame, cm and cm/s); the engine int is n.
     */
    private static PhysicsState.Body softState(Bullet3SoftBody b) {
        float[] t = new float[PhysicsState.TRANSFORM_FLOATS];
        org.graspsim.core.math.Pose p = b.pose();
        Matrix3f m = Jme.matrix(p.rotation());
        for (int r = 0; r < 3; r++) {
            for (int c = 0; c < 3; c++) {
                t[r * 3 + c] = m.get(r, c);
            }
        }
        put(t, 9, p.position());
        float[] v = new float[PhysicsState.VELOCITY_FLOATS];
        put(v, 0, b.linearVelocity());
        put(v, 3, b.angularVelocity());
        float[] x = b.nodeLocations();
        float[] u = b.nodeVelocities();
        float[] nodes = new float[x.length + u.length];
        System.arraycopy(x, 0, nodes, 0, x.length);
        System.arraycopy(u, 0, nodes, x.length, u.length);
        return new PhysicsState.Body(b.name(), t, v, List.of(), nodes, new int[] {b.nodeCount()});
    }

    /**
     * The contact points as information only: positions on A and B, normal, distance, impulse (they
     * cannot be written back, see the class comment).
     */
    private List<PhysicsState.Manifold> contactCache() {
        List<PhysicsState.Manifold> out = new ArrayList<>();
        Map<String, Integer> ordinals = new HashMap<>();
        for (Contact c : contacts()) {
            String key = c.bodyA() + "\u0000" + c.bodyB();
            int ordinal = ordinals.merge(key, 1, Integer::sum) - 1;
            float[] f = new float[POINT_FLOATS];
            put(f, 0, c.positionOnA());
            put(f, 3, c.positionOnB());
            put(f, 6, c.normalOnB());
            f[9] = (float) c.distance();
            f[10] = (float) c.impulse();
            out.add(
                    new PhysicsState.Manifold(
                            c.bodyA(),
                            c.bodyB(),
                            ordinal,
                            List.of(new PhysicsState.Point(f, new int[0]))));
        }
        return out;
    }

    @Override
    protected List<String> restore(PhysicsState state) {
        List<String> lost = new ArrayList<>();
        for (PhysicsState.Body s : state.bodies()) {
            if (bodies().get(s.name()) instanceof Bullet3SoftBody b) {
                restoreSoft(b, s, lost);
            }
        }
        for (PhysicsState.Body s : state.bodies()) {
            if (bodies().get(s.name()) instanceof Bullet3SoftBody) {
                continue;
            }
            if (s.transform().length != PhysicsState.TRANSFORM_FLOATS
                    || s.velocity().length != PhysicsState.VELOCITY_FLOATS
                    || s.engineFloats().length != 1
                    || s.engineInts().length != 1) {
                throw new IllegalArgumentException(
                        "body '"
                                + s.name()
                                + "': a Bullet 3 body"
                                + " state has 12 + 6 floats, 1 engine float and 1 engine int");
            }
        }
        for (PhysicsState.Body s : state.bodies()) {
            if (!(bodies().get(s.name()) instanceof Bullet3Body b)) {
                continue;
            }
            PhysicsRigidBody rb = b.rigidBody();
            if (rb.isStatic()) {
                continue;
            }
            float[] t = s.transform();
            rb.setPhysicsLocation(new Vector3f(t[9], t[10], t[11]));
            rb.setPhysicsRotation(
                    new Matrix3f(t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8]));
            float[] v = s.velocity();
            if (!rb.isDynamic()) {
                b.restoreKinematicVelocity(new Vec3(v[0], v[1], v[2]), new Vec3(v[3], v[4], v[5]));
                continue;
            }
            rb.setLinearVelocity(new Vector3f(v[0], v[1], v[2]));
            rb.setAngularVelocity(new Vector3f(v[3], v[4], v[5]));
            b.restorePendingTorques(s.pendingTorques());
            rb.setDeactivationTime(s.engineFloats()[0]);
        }
        for (Bullet3Body b : bbodies) {
            b.stale();
        }
        contactsCache = null;
        manifoldCount = -1;
        if (!state.manifolds().isEmpty()) {
            lost.add(
                    state.manifolds().size()
                            + " contact points: Bullet 3's contact cache"
                            + " cannot be restored, so the next step finds the contacts afresh (without"
                            + " the solver's warm start); the run continues close to, not exactly as,"
                            + " the original");
        }
        return lost;
    }

    /**
     * Restores a soft body's node velocities exactly. Libbulletjme 23.1.0 has no setter for a
     * node's position (only a rigid translation, rotation or scale of all nodes), so the membrane
     * is translated to put its node centre where it was, and the shape it had is reported as lost
     * (the deformation is rebuilt by the next steps from the restored velocities and forces; a body
     * captured at rest in its rest shape comes back exactly up to float rounding of the
     * translation).
     */
    private static void restoreSoft(Bullet3SoftBody b, PhysicsState.Body s, List<String> lost) {
        int n = b.nodeCount();
        if (s.engineInts().length != 1
                || s.engineInts()[0] != n
                || s.engineFloats().length != 6 * n) {
            throw new IllegalArgumentException(
                    "body '"
                            + s.name()
                            + "': a soft body state of"
                            + " this world has "
                            + n
                            + " nodes (6·"
                            + n
                            + " engine floats)");
        }
        float[] x = java.util.Arrays.copyOfRange(s.engineFloats(), 0, 3 * n);
        float[] u = java.util.Arrays.copyOfRange(s.engineFloats(), 3 * n, 6 * n);
        float[] now = b.nodeLocations();
        double dx = 0;
        double dy = 0;
        double dz = 0;
        double worst = 0;
        for (int i = 0; i < n; i++) {
            dx += x[3 * i] - now[3 * i];
            dy += x[3 * i + 1] - now[3 * i + 1];
            dz += x[3 * i + 2] - now[3 * i + 2];
        }
        dx /= n;
        dy /= n;
        dz /= n;
        if (dx != 0 || dy != 0 || dz != 0) {
            b.softBody().applyTranslation(new Vector3f((float) dx, (float) dy, (float) dz));
        }
        b.stale();
        now = b.nodeLocations();
        for (int i = 0; i < 3 * n; i++) {
            worst = Math.max(worst, Math.abs(now[i] - x[i]));
        }
        b.restoreVelocities(u);
        if (worst > 0) {
            lost.add(
                    "soft body '"
                            + s.name()
                            + "': node positions cannot be set one by one"
                            + " through Libbulletjme; the membrane was moved to its saved centre, its"
                            + " nodes are up to "
                            + String.format(java.util.Locale.ROOT, "%.3g", worst)
                            + " cm from their saved positions (velocities restored exactly)");
        }
    }

    private static void put(float[] f, int at, Vector3f v) {
        f[at] = v.x;
        f[at + 1] = v.y;
        f[at + 2] = v.z;
    }

    private static void put(float[] f, int at, Vec3 v) {
        f[at] = (float) v.x();
        f[at + 1] = (float) v.y();
        f[at + 2] = (float) v.z();
    }
}
