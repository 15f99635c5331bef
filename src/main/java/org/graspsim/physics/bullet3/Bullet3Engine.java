package org.graspsim.physics.bullet3;

import com.jme3.bullet.PhysicsSoftSpace;
import com.jme3.bullet.PhysicsSpace;
import com.jme3.bullet.RotationOrder;
import com.jme3.bullet.SolverType;
import com.jme3.bullet.collision.PhysicsCollisionObject;
import com.jme3.bullet.collision.shapes.BoxCollisionShape;
import com.jme3.bullet.collision.shapes.CapsuleCollisionShape;
import com.jme3.bullet.collision.shapes.CollisionShape;
import com.jme3.bullet.collision.shapes.CompoundCollisionShape;
import com.jme3.bullet.collision.shapes.CylinderCollisionShape;
import com.jme3.bullet.collision.shapes.GImpactCollisionShape;
import com.jme3.bullet.collision.shapes.HullCollisionShape;
import com.jme3.bullet.collision.shapes.MeshCollisionShape;
import com.jme3.bullet.collision.shapes.SphereCollisionShape;
import com.jme3.bullet.collision.shapes.infos.IndexedMesh;
import com.jme3.bullet.joints.Constraint;
import com.jme3.bullet.joints.HingeJoint;
import com.jme3.bullet.joints.New6Dof;
import com.jme3.bullet.joints.Point2PointJoint;
import com.jme3.bullet.joints.motors.MotorParam;
import com.jme3.bullet.objects.PhysicsRigidBody;
import com.jme3.math.Vector3f;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Vec3;
import org.graspsim.mesh.TriangleMesh;
import org.graspsim.physics.BodyLayout;
import org.graspsim.physics.DiscRim;
import org.graspsim.physics.MeshGeometry;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.physics.PhysicsBuilder;
import org.graspsim.physics.PhysicsWorld;
import org.graspsim.world.AssembledWorld;
import org.graspsim.world.JointPlan;
import org.graspsim.world.Limit;
import org.graspsim.world.Shape;
import org.graspsim.world.SoftBodySpec;

/**
 * Makes a native Bullet 3 world (Libbulletjme, single precision, single-threaded) of the builder's
 * layouts, in graspsim's units (cm, g, s).
 *
 * <p>Shapes: boxes, spheres, cylinders and capsules along y, compounds of them at the parts' poses,
 * hulls of the simplified hull points, GImpact meshes for concave dynamic bodies and BVH meshes for
 * static ones; margins as on JBullet ({@link PhysicsBuilder#margin}, {@link
 * MeshGeometry#MESH_MARGIN}). Bodies: the location is the centre of mass; the inverse inertia is
 * set from the principal moments after the mass (Libbulletjme's own compound inertia comes from the
 * bounding box). Kinematic bodies are placed before they are made kinematic (otherwise the first
 * step sees a jump). Joints: {@link HingeJoint} (btHingeConstraint) for hinges, {@link New6Dof}
 * constraints on the joint frames for sliders and fixed joints, point-to-point for ball joints;
 * linked bodies do not collide.
 *
 * <p>Soft bodies (issue 19, {@link Bullet3SoftBody}): a world with one is built in a {@link
 * PhysicsSoftSpace} (with the sequential impulse solver whatever is asked; with {@link
 * ContactMaterialSpace.Soft} when materials also need the per-contact friction rule); a world
 * without stays in a plain space and steps exactly as before.
 *
 * <p>Solver: the world's {@code <config><solver>}: Bullet's sequential impulse solver ({@link
 * SolverType#SI}, the default), NNCG, or the MLCP solver with Dantzig's or Lemke's method.
 */
public final class Bullet3Engine {
    /**
     * A hinge limit's correction: Bullet 3 asks the row for (joint ERP × error / dt) × bias once
     * the limit is passed; with Bullet's joint ERP of 0.2 a bias of 1.5 corrects 0.3 of the error
     * per step, as JBullet's hinge limit does (its bias 0.3 on the whole error). Bullet's own
     * default, 0.3, leaves a limit that moves with another joint (J1's upper limit at J2's angle)
     * about 2.4° behind.
     */
    static final float LIMIT_BIAS = 1.5f;

    /**
     * The bias of a hinge limit that a coupling moves every step ({@link Bullet3Joint#applyLimits},
     * the Shadow Hand's J1 &le; J2 limit following J2): with Bullet's joint ERP of 0.2 the row asks
     * for the whole error in one step. Bullet solves a hinge limit only once it is passed at the
     * step's start, as a stop at rest; a stop that moves by {@code u} per step is then followed
     * {@code u / (ERP × bias)} behind, 3.3 steps of its travel with {@link #LIMIT_BIAS}, one step
     * with this. JBullet's limit, active already within its softness margin, needs no such help.
     * Measured with the J0 sweep of ModelsTest (J1 − J2, worst, mf / ff): 0.55° / 2.7° with 1.5,
     * 0.24° / 1.29° with 3, 0.23° / 0.69° with 5 (JBullet 0.02° / 1.26°).
     *
     * <p>Before the hinge's motor became a constraint of its own (Bullet3Engine#motorConstraint)
     * the lag was hidden: btHingeConstraint adds the motor's target velocity (times the bias) to
     * the limit row's target while the limit is active, and the row is unbounded on the side away
     * from the limit, so a motor pulling away from the limit drove the joint there with unbounded
     * torque (main: 0.11° / 0.14°).
     */
    static final float MOVING_LIMIT_BIAS = 5f;

    /**
     * Bullet 3's "relaxation" of a hinge limit is a restitution (the row asks for minus the
     * incoming velocity): 0 stops the joint at the limit, as JBullet's relaxation 1 does.
     */
    static final float LIMIT_RELAXATION = 0f;

    /** The collision group of dynamic bodies. */
    private static final int MOVING_GROUP = PhysicsCollisionObject.COLLISION_GROUP_01;

    /** The collision group of static and kinematic bodies: they collide with dynamic ones only. */
    private static final int FIXED_GROUP = PhysicsCollisionObject.COLLISION_GROUP_02;

    /** Unused by Bullet 3's constraint rows; its default. */
    static final float LIMIT_SOFTNESS = 0.9f;

    /**
     * The mass given to kinematic bodies, g: so large that Bullet's joints treat them as immovable,
     * as JBullet does (its kinematic bodies have no mass). Bullet 3's 6-DOF and hinge constraints
     * split each joint's position correction between the two bodies by their inverse masses and
     * count a body as fixed only below an inverse mass of SIMD_EPSILON (1.2e-7); the zero linear
     * factor that keeps a kinematic body still does not enter that split. Measured with a mass of 1
     * g: the hand's wrist joint (WRJ2, on the kinematic forearm) stood 1.68 cm apart after 1 s
     * (JBullet 0.004 cm) and the palm hung 1-2 cm low, so four 7.3 scenarios failed; with this mass
     * 0.005 cm and the palm within 0.03 cm of JBullet's.
     */
    static final float KINEMATIC_MASS = 1e12f;

    private Bullet3Engine() {}

    /**
     * Builds the Bullet 3 world with the solver its configuration names.
     *
     * @param world the assembled world
     * @param layouts every body's layout, in creation order
     * @return the world, ready to step
     * @throws IllegalStateException if the native library cannot be loaded
     */
    public static PhysicsWorld build(AssembledWorld world, List<BodyLayout> layouts) {
        return build(world, layouts, solverType(world.config().solver().solver()));
    }

    /**
     * Bullet's solver type for the world format's solver.
     *
     * @param s the solver of {@code <config><solver>}
     * @return Libbulletjme's solver type
     */
    static SolverType solverType(org.graspsim.world.PhysicsSolver s) {
        return switch (s) {
            case SEQUENTIAL_IMPULSE -> SolverType.SI;
            case NNCG -> SolverType.NNCG;
            case DANTZIG -> SolverType.Dantzig;
            case LEMKE -> SolverType.Lemke;
        };
    }

    /**
     * Builds the Bullet 3 world with a chosen constraint solver.
     *
     * @param world the assembled world
     * @param layouts every body's layout, in creation order
     * @param solver Bullet's solver
     * @return the world, ready to step
     * @throws IllegalStateException if the native library cannot be loaded
     */
    static PhysicsWorld build(AssembledWorld world, List<BodyLayout> layouts, SolverType solver) {
        NativeBullet.ensureLoaded();
        float extent = 1e5f; // cm: the broadphase's world box (DBVT ignores it)
        Vector3f min = new Vector3f(-extent, -extent, -extent);
        Vector3f max = new Vector3f(extent, extent, extent);
        // per-contact friction (issue 19) only where a material asks for it; a soft space
        // only when the world has soft bodies (issue 19)
        boolean callbacks =
                ContactMaterialSpace.needed(layouts.stream().map(BodyLayout::material).toList());
        boolean anySoft = layouts.stream().anyMatch(l -> softSpec(l) != null);
        PhysicsSpace space;
        if (anySoft) {
            space =
                    callbacks
                            ? new ContactMaterialSpace.Soft(
                                    min, max, PhysicsSpace.BroadphaseType.DBVT)
                            : new PhysicsSoftSpace(min, max, PhysicsSpace.BroadphaseType.DBVT);
        } else {
            space =
                    callbacks
                            ? new ContactMaterialSpace(
                                    min, max, PhysicsSpace.BroadphaseType.DBVT, solver)
                            : new PhysicsSpace(min, max, PhysicsSpace.BroadphaseType.DBVT, solver);
        }
        space.setGravity(Jme.vector(world.config().gravity()));
        matchJBulletSolverInfo(space.getSolverInfo());
        Map<String, Bullet3Body> bodies = new LinkedHashMap<>();
        Map<String, Bullet3SoftBody> softBodies = new LinkedHashMap<>();
        Map<String, PhysicsBody> all = new LinkedHashMap<>();
        for (BodyLayout l : layouts) {
            SoftBodySpec spec = softSpec(l);
            if (spec != null) {
                Bullet3SoftBody sb = new Bullet3SoftBody(l, spec);
                softBodies.put(l.plan().name(), sb);
                all.put(l.plan().name(), sb);
            } else {
                Bullet3Body b = body(l);
                bodies.put(l.plan().name(), b);
                all.put(l.plan().name(), b);
            }
        }
        Map<String, Bullet3Joint> joints = new LinkedHashMap<>();
        for (JointPlan plan : world.joints()) {
            joints.put(plan.name(), joint(plan, bodies));
        }
        for (PhysicsBody b : all.values()) {
            space.addCollisionObject(
                    b instanceof Bullet3SoftBody sb
                            ? sb.softBody()
                            : ((Bullet3Body) b).rigidBody());
        }
        for (Bullet3Joint j : joints.values()) {
            if (j.constraint() != null) {
                // the one place where collision pairs are filtered (world.CollisionFilter)
                if (j.constraint() instanceof com.jme3.bullet.joints.Constraint c) {
                    c.setCollisionBetweenLinkedBodies(!world.collisionFilter().excludes(j.plan()));
                }
                space.addJoint(j.constraint());
            }
            if (j.motorConstraint() != null) {
                j.motorConstraint()
                        .setCollisionBetweenLinkedBodies(
                                !world.collisionFilter().excludes(j.plan()));
                space.addJoint(j.motorConstraint());
            }
        }
        Bullet3World w = new Bullet3World(space, callbacks, all, bodies, softBodies, joints);
        w.setIterations(world.config().iterations());
        return w;
    }

    /**
     * Gives Bullet 3's solver JBullet's contact semantics where their defaults differ: Bullet 3
     * solves penetration with split impulses (a separate position pass, no velocity added), JBullet
     * 1.0.3 with Baumgarte stabilisation in the velocity solve (ContactSolverInfo: splitImpulse
     * false, erp 0.2 for contacts and joints). Bullet 3 splits only penetrations deeper than its
     * threshold (0.04 units, here 0.4 mm), so in the 7.3 scenarios this changed nothing measurable;
     * it keeps deep overlaps resolved as on JBullet.
     *
     * <p>Friction: JBullet gives every contact point two friction rows (along the sliding velocity
     * or, at rest, any tangent, and the tangent across it) and keeps the directions for the point's
     * life (ManifoldPoint.lateralFrictionInitialized); Bullet 3 by default gives one row and
     * recomputes it every step. Use2Directions and CacheDirection give Bullet 3 JBullet's rule.
     * Measured: with one row the thumb pinch of grasp-lift-cube let the 20 g cube slip out during
     * the hold (it fell back to the table at 7.8 s; JBullet holds it), with two rows it is held.
     */
    private static void matchJBulletSolverInfo(com.jme3.bullet.SolverInfo info) {
        info.setMode(
                info.mode()
                        | com.jme3.bullet.SolverMode.Use2Directions
                        | com.jme3.bullet.SolverMode.CacheDirection);
        info.setSplitImpulseEnabled(false);
        info.setContactErp(0.2f);
        info.setJointErp(0.2f);
    }

    // ---- bodies ------------------------------------------------------------------------------

    /** A layout's soft-body parameters (issue 19), null for a rigid body. */
    private static SoftBodySpec softSpec(BodyLayout l) {
        List<org.graspsim.world.GeometrySpec> g = l.plan().prototype().geometries();
        return g.size() == 1 ? g.get(0).soft().orElse(null) : null;
    }

    private static Bullet3Body body(BodyLayout l) {
        boolean isStatic = l.plan().isStatic();
        CollisionShape shape;
        List<BodyLayout.Part> parts = l.parts();
        BodyLayout.Part single = l.soleShape();
        if (single != null) {
            shape =
                    single.primitive() != null
                            ? primitive(single.primitive())
                            : meshShape(single.mesh(), single.inBody().inverse(), isStatic);
        } else {
            CompoundCollisionShape compound = new CompoundCollisionShape(parts.size());
            for (BodyLayout.Part p : parts) {
                CollisionShape child =
                        p.primitive() != null
                                ? primitive(p.primitive())
                                : meshShape(p.mesh(), Pose.IDENTITY, isStatic);
                compound.addChildShape(
                        child,
                        Jme.vector(p.inBody().position()),
                        Jme.matrix(p.inBody().rotation()));
            }
            shape = compound;
        }
        PhysicsRigidBody rb;
        if (isStatic) {
            rb = new PhysicsRigidBody(shape, PhysicsRigidBody.massForStatic);
        } else {
            // kinematic bodies need a positive mass before they are made kinematic
            float mass = l.dynamic() ? (float) l.mass().mass() : KINEMATIC_MASS;
            rb = new PhysicsRigidBody(shape, mass);
            if (l.dynamic()) {
                Vec3 i = l.inertia();
                rb.setInverseInertiaLocal(
                        new Vector3f(inverse(i.x()), inverse(i.y()), inverse(i.z())));
            }
        }
        rb.setPhysicsLocation(Jme.vector(l.start().position()));
        rb.setPhysicsRotation(Jme.matrix(l.start().rotation()));
        if (!l.contactResponse()) {
            rb.setContactResponse(false);
        }
        if (l.kinematic()) {
            // Bullet's solver still gives a kinematic body with mass its inverse mass, so
            // contacts would push it back (measured: the paddle lagged 0.2° behind its
            // command): zero linear and angular factors make it immovable to the solver
            rb.setLinearFactor(new Vector3f());
            rb.setAngularFactor(0f);
            rb.setKinematic(true);
        }
        if (!l.dynamic()) {
            // as JBullet's addRigidBody files static and kinematic bodies: they never collide
            // with each other (the arm's kinematic links overlap at their joints and touch the
            // static floor); the pairs cost a collision test every step and gave contacts that
            // JBullet does not report
            rb.setCollisionGroup(FIXED_GROUP);
            rb.setCollideWithGroups(MOVING_GROUP);
        } else {
            rb.setCollisionGroup(MOVING_GROUP);
            rb.setCollideWithGroups(MOVING_GROUP | FIXED_GROUP);
        }
        rb.setFriction((float) l.material().friction());
        rb.setRestitution((float) l.material().restitution());
        Bullet3Body body = new Bullet3Body(l, rb);
        rb.setUserObject(body);
        return body;
    }

    private static float inverse(double moment) {
        return moment > 0 ? (float) (1 / moment) : 0f;
    }

    /**
     * The collision shape of a prepared mesh with its points moved into another frame.
     *
     * @param frame the frame the shape is built in, relative to the geometry block's frame
     */
    private static CollisionShape meshShape(MeshGeometry.Prepared p, Pose frame, boolean isStatic) {
        Pose inv = frame.inverse();
        if (p.collision() == Shape.Collision.HULL) {
            List<Vector3f> points = new ArrayList<>();
            for (Vec3 v : p.hull()) {
                points.add(Jme.vector(inv.transform(v)));
            }
            HullCollisionShape hull = new HullCollisionShape(points);
            hull.setMargin(MeshGeometry.MESH_MARGIN);
            return hull;
        }
        IndexedMesh mesh = indexedMesh(p.mesh().transformed(inv));
        if (isStatic) {
            return new MeshCollisionShape(true, mesh);
        }
        GImpactCollisionShape g = new GImpactCollisionShape(mesh);
        g.setMargin(MeshGeometry.MESH_MARGIN);
        return g;
    }

    private static IndexedMesh indexedMesh(TriangleMesh mesh) {
        if (mesh.triangleCount() == 0) {
            throw new IllegalArgumentException("a concave shape needs at least one triangle");
        }
        Vector3f[] vertices = new Vector3f[mesh.vertexCount()];
        for (int i = 0; i < vertices.length; i++) {
            vertices[i] =
                    new Vector3f(
                            (float) mesh.coordinate(i, 0),
                            (float) mesh.coordinate(i, 1),
                            (float) mesh.coordinate(i, 2));
        }
        int[] indices = new int[mesh.triangleCount() * 3];
        for (int t = 0; t < mesh.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                indices[t * 3 + k] = mesh.corner(t, k);
            }
        }
        return new IndexedMesh(vertices, indices);
    }

    private static CollisionShape primitive(Shape s) {
        if (s instanceof Shape.Box b) {
            Vec3 half = b.size().times(0.5);
            BoxCollisionShape box = new BoxCollisionShape(Jme.vector(half));
            box.setMargin(margin(Math.min(half.x(), Math.min(half.y(), half.z()))));
            return box;
        }
        if (s instanceof Shape.Sphere sp) {
            return new SphereCollisionShape((float) sp.radius());
        }
        if (s instanceof Shape.Cylinder c) {
            Vec3 half = new Vec3(c.radius(), c.length() / 2, c.radius());
            CylinderCollisionShape cyl =
                    new CylinderCollisionShape(Jme.vector(half), PhysicsSpace.AXIS_Y);
            cyl.setMargin(margin(Math.min(c.radius(), c.length() / 2)));
            return DiscRim.of(c).map(rim -> withRim(cyl, rim)).orElse(cyl);
        }
        if (s instanceof Shape.Capsule c) {
            return new CapsuleCollisionShape(
                    (float) c.radius(), (float) (c.length() - 2 * c.radius()), PhysicsSpace.AXIS_Y);
        }
        throw new IllegalArgumentException("not a primitive: " + s);
    }

    /** A disc: the cylinder and its rim spheres ({@link DiscRim}) in one compound. */
    private static CollisionShape withRim(CylinderCollisionShape cyl, DiscRim rim) {
        CompoundCollisionShape compound = new CompoundCollisionShape(1 + rim.centres().size());
        compound.addChildShape(cyl);
        for (Vec3 centre : rim.centres()) {
            compound.addChildShape(
                    new SphereCollisionShape((float) rim.sphereRadius()), Jme.vector(centre));
        }
        return compound;
    }

    private static float margin(double smallestHalfExtent) {
        return (float) PhysicsBuilder.margin(smallestHalfExtent);
    }

    // ---- joints ------------------------------------------------------------------------------

    private static Bullet3Joint joint(JointPlan plan, Map<String, Bullet3Body> bodies) {
        Bullet3Body parent = bodies.get(plan.parentBody());
        Bullet3Body child = bodies.get(plan.childBody());
        Pose[] frames = PhysicsBuilder.jointFrames(plan, parent, child);
        Constraint c =
                PhysicsBuilder.fixedBoth(parent, child)
                        ? null
                        : constraint(
                                plan, parent.rigidBody(), child.rigidBody(), frames[0], frames[1]);
        if (c != null) {
            c.setCollisionBetweenLinkedBodies(false);
        }
        for (Bullet3Body b : List.of(parent, child)) {
            if (!b.isStatic()) {
                b.rigidBody().setEnableSleep(false);
            }
        }
        double offset = 0;
        New6Dof motor = null;
        if (c instanceof HingeJoint h) {
            offset = h.getHingeAngle() + startAngle(parent, child, frames[0], frames[1]);
            Limit l = plan.limit().orElse(null);
            if (l != null) {
                setHingeLimit(
                        h,
                        offset,
                        Math.toRadians(l.lower()),
                        Math.toRadians(l.upper()),
                        LIMIT_BIAS);
            }
            if (!child.isKinematic()) {
                motor =
                        motorConstraint(
                                parent.rigidBody(), child.rigidBody(), frames[0], frames[1]);
            }
        }
        return new Bullet3Joint(
                plan, parent, child, frames[0], frames[1], c, motor, child.isKinematic(), offset);
    }

    /**
     * A hinge's motor as a constraint of its own: a {@link New6Dof} on the joint frames with every
     * DOF free and the rotation motor about z (DOF 5), one solver row while the motor is on, none
     * while it is off.
     *
     * <p>Why not btHingeConstraint's own motor: Bullet 3 solves a hinge's motor and limit in one
     * row, and while the limit is active the row's impulse bounds are the limit's (one-sided), not
     * the motor's. A hinge resting on a limit and pulled away from it by a load then has no motor
     * for that step: the load accelerates it freely. Measured with the hand's MF J1 (limits 0 ..
     * J2's angle, J1 at 0) and 0.1 N·m, below J1's 0.25 N·m motor: J1 jumped 13.6° in one 2 ms step
     * (0.4 N·m: 97°, the divergence guard stopped the run); JBullet's hinge, with separate limit
     * and motor impulses, moves it 0.009°. btGeneric6DofSpring2Constraint gives motor and limit
     * separate rows, as JBullet does.
     */
    private static New6Dof motorConstraint(
            PhysicsRigidBody a, PhysicsRigidBody b, Pose inA, Pose inB) {
        New6Dof d = sixDof(a, b, inA, inB);
        for (int dof = 0; dof < 6; dof++) {
            free(d, dof);
        }
        return d;
    }

    /** A {@link New6Dof} on the joint frames (Euler order XYZ), its DOFs as Bullet leaves them. */
    private static New6Dof sixDof(PhysicsRigidBody a, PhysicsRigidBody b, Pose inA, Pose inB) {
        return new New6Dof(
                a,
                b,
                Jme.vector(inA.position()),
                Jme.vector(inB.position()),
                Jme.matrix(inA.rotation()),
                Jme.matrix(inB.rotation()),
                RotationOrder.XYZ);
    }

    /**
     * Our hinge angle at the start (as {@link org.graspsim.physics.PhysicsJoint#angle} measures
     * it): the child's joint frame x axis about the parent's joint frame z axis, rad.
     */
    private static double startAngle(
            Bullet3Body parent, Bullet3Body child, Pose inParent, Pose inChild) {
        Pose a = parent.pose().times(inParent);
        Pose b = child.pose().times(inChild);
        Vec3 xb = b.transformVector(Vec3.X);
        return Math.atan2(xb.dot(a.transformVector(Vec3.Y)), xb.dot(a.transformVector(Vec3.X)));
    }

    private static Constraint constraint(
            JointPlan plan, PhysicsRigidBody a, PhysicsRigidBody b, Pose inA, Pose inB) {
        if (plan.type() == org.graspsim.world.JointType.BALL) {
            return new Point2PointJoint(
                    a, b, Jme.vector(inA.position()), Jme.vector(inB.position()));
        }
        if (plan.type() == org.graspsim.world.JointType.HINGE) {
            // btHingeConstraint: 5 locked rows and one row for limit and motor together, where
            // a New6Dof hinge takes 5 + 2 (a limit with lower < upper) + 1 (the motor) rows in
            // every solver iteration; its zero angle is Bullet's own (see joint())
            return new HingeJoint(
                    a,
                    b,
                    Jme.vector(inA.position()),
                    Jme.vector(inB.position()),
                    Jme.vector(inA.transformVector(Vec3.Z)),
                    Jme.vector(inB.transformVector(Vec3.Z)));
        }
        New6Dof d = sixDof(a, b, inA, inB);
        for (int dof = 0; dof < 6; dof++) {
            lock(d, dof);
        }
        Limit l = plan.limit().orElse(null);
        switch (plan.type()) {
            case SLIDER -> {
                if (l == null) {
                    free(d, 2);
                } else {
                    setSliderLimit(d, l.lower(), l.upper());
                }
            }
            case FIXED -> {}
            default -> throw new IllegalStateException("joint type " + plan.type());
        }
        return d;
    }

    private static void lock(New6Dof d, int dof) {
        d.set(MotorParam.LowerLimit, dof, 0f);
        d.set(MotorParam.UpperLimit, dof, 0f);
    }

    /** Lower above upper frees a DOF. */
    private static void free(New6Dof d, int dof) {
        d.set(MotorParam.LowerLimit, dof, 1f);
        d.set(MotorParam.UpperLimit, dof, -1f);
    }

    /** A slider's limits along its axis (the joint frame's z, linear DOF 2), cm. */
    static void setSliderLimit(New6Dof d, double lo, double hi) {
        d.set(MotorParam.LowerLimit, 2, (float) lo);
        d.set(MotorParam.UpperLimit, 2, (float) hi);
    }

    /**
     * Sets a hinge's limits. Bullet's hinge angle runs against ours (a rotation of the child by +φ
     * about the axis is −φ in btHingeConstraint::getHingeAngle, which also matches a rod released
     * against [-60°, 120°] stopping at our -60°) and has its own zero: Bullet's angle is {@code
     * offset − ours}, so our [lo, hi] is Bullet's [offset − hi, offset − lo]. Limits beyond ±180°
     * cannot be expressed and are left out (lower above upper: no limit), as on JBullet. The
     * limit's bias and relaxation: {@link #LIMIT_BIAS}, {@link #LIMIT_RELAXATION}.
     *
     * @param offset Bullet's angle at our zero, rad
     * @param lo our lower limit, rad
     * @param hi our upper limit, rad
     * @param bias the limit's bias: {@link #LIMIT_BIAS}, or {@link #MOVING_LIMIT_BIAS} for limits a
     *     coupling moves
     */
    static void setHingeLimit(HingeJoint h, double offset, double lo, double hi, float bias) {
        if (lo < -Math.PI || hi > Math.PI) {
            h.setLimit(1f, -1f);
            return;
        }
        h.setLimit(
                (float) (offset - Math.max(lo, hi)),
                (float) (offset - lo),
                LIMIT_SOFTNESS,
                bias,
                LIMIT_RELAXATION);
    }
}
