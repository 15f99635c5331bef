package org.graspsim.physics.jbullet;

import com.bulletphysics.collision.broadphase.DbvtBroadphase;
import com.bulletphysics.collision.dispatch.CollisionDispatcher;
import com.bulletphysics.collision.dispatch.CollisionFlags;
import com.bulletphysics.collision.dispatch.CollisionObject;
import com.bulletphysics.collision.dispatch.DefaultCollisionConfiguration;
import com.bulletphysics.collision.shapes.BoxShape;
import com.bulletphysics.collision.shapes.CapsuleShape;
import com.bulletphysics.collision.shapes.CollisionShape;
import com.bulletphysics.collision.shapes.CompoundShape;
import com.bulletphysics.collision.shapes.CylinderShape;
import com.bulletphysics.collision.shapes.SphereShape;
import com.bulletphysics.dynamics.RigidBody;
import com.bulletphysics.dynamics.RigidBodyConstructionInfo;
import com.bulletphysics.dynamics.constraintsolver.Generic6DofConstraint;
import com.bulletphysics.dynamics.constraintsolver.HingeConstraint;
import com.bulletphysics.dynamics.constraintsolver.Point2PointConstraint;
import com.bulletphysics.dynamics.constraintsolver.SequentialImpulseConstraintSolver;
import com.bulletphysics.dynamics.constraintsolver.SliderConstraint;
import com.bulletphysics.dynamics.constraintsolver.TypedConstraint;
import com.bulletphysics.linearmath.DefaultMotionState;
import com.bulletphysics.linearmath.ScalarUtil;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.vecmath.Vector3f;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.BodyLayout;
import org.graspsim.physics.DiscRim;
import org.graspsim.physics.MeshGeometry;
import org.graspsim.physics.PhysicsBuilder;
import org.graspsim.physics.PhysicsWorld;
import org.graspsim.world.AssembledWorld;
import org.graspsim.world.JointPlan;
import org.graspsim.world.Limit;
import org.graspsim.world.Shape;

/**
 * Makes a JBullet world of the builder's layouts.
 *
 * <p>Collision margins: {@link PhysicsBuilder#MARGIN}, but at most a fifth of the smallest half
 * extent, and inside the shape (boxes and cylinders keep their outer size). Joints: JBullet's hinge
 * frame is set up so that its angle has our sign; sliders move along JBullet's frame x, which is
 * turned onto our z; fixed joints are 6-DoF constraints with every axis locked; ball joints
 * point-to-point constraints. Bodies that a joint links do not collide with each other.
 */
public final class JBulletEngine {
    /**
     * The torque cap of a fixed joint's angular locks, g·cm²/s² (1e30: none; times a timestep it
     * stays finite in float).
     */
    static final float UNCAPPED_LIMIT_FORCE = 1e30f;

    private JBulletEngine() {}

    /**
     * Builds the JBullet world.
     *
     * @param world the assembled world (configuration, joints)
     * @param layouts every body's layout, in creation order
     * @return the world, ready to step
     */
    public static PhysicsWorld build(AssembledWorld world, List<BodyLayout> layouts) {
        DefaultCollisionConfiguration config = new DefaultCollisionConfiguration();
        CollisionDispatcher dispatcher = new CollisionDispatcher(config);
        CanonicalDynamicsWorld dynamics =
                new CanonicalDynamicsWorld(
                        dispatcher,
                        new DbvtBroadphase(),
                        new SequentialImpulseConstraintSolver(),
                        config);
        dynamics.setGravity(Converter.toBullet(world.config().gravity()));
        MeshShapes.registerGImpact(dispatcher);
        Map<String, JBulletBody> bodies = new LinkedHashMap<>();
        for (BodyLayout l : layouts) {
            bodies.put(l.plan().name(), body(l));
        }
        Map<String, JBulletJoint> joints = new LinkedHashMap<>();
        for (JointPlan plan : world.joints()) {
            joints.put(plan.name(), joint(plan, bodies));
        }
        for (JBulletBody b : bodies.values()) {
            dynamics.addRigidBody(b.rigidBody());
        }
        for (JBulletJoint j : joints.values()) {
            if (j.constraint() != null) {
                // the one place where collision pairs are filtered (world.CollisionFilter)
                dynamics.addConstraint(j.constraint(), world.collisionFilter().excludes(j.plan()));
            }
        }
        JBulletWorld w = new JBulletWorld(dynamics, dispatcher, bodies, joints);
        w.setIterations(world.config().iterations());
        return w;
    }

    // ---- bodies ------------------------------------------------------------------------------

    private static JBulletBody body(BodyLayout l) {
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
            CompoundShape compound = new CompoundShape();
            for (BodyLayout.Part p : parts) {
                CollisionShape child =
                        p.primitive() != null
                                ? primitive(p.primitive())
                                : meshShape(p.mesh(), Pose.IDENTITY, isStatic);
                compound.addChildShape(Converter.toBullet(p.inBody()), child);
            }
            shape = compound;
        }
        RigidBodyConstructionInfo info =
                new RigidBodyConstructionInfo(
                        (float) l.engineMass(),
                        new DefaultMotionState(Converter.toBullet(l.start())),
                        shape,
                        Converter.toBullet(l.inertia()));
        info.friction = (float) l.material().friction();
        info.restitution = (float) l.material().restitution();
        RigidBody rb = new RigidBody(info);
        rb.setWorldTransform(Converter.toBullet(l.start()));
        if (!l.contactResponse()) {
            rb.setCollisionFlags(rb.getCollisionFlags() | CollisionFlags.NO_CONTACT_RESPONSE);
        }
        if (l.kinematic()) {
            rb.setCollisionFlags(rb.getCollisionFlags() | CollisionFlags.KINEMATIC_OBJECT);
            rb.setActivationState(CollisionObject.DISABLE_DEACTIVATION);
        }
        JBulletBody body = new JBulletBody(l, rb);
        rb.setUserPointer(body);
        return body;
    }

    /**
     * The collision shape of a prepared mesh with its points moved into another frame.
     *
     * @param p the prepared mesh
     * @param frame the frame the shape is built in, relative to the geometry block's frame
     * @param isStatic whether the body is static (BVH) or not (GImpact) for concave meshes
     */
    private static CollisionShape meshShape(MeshGeometry.Prepared p, Pose frame, boolean isStatic) {
        Pose inv = frame.inverse();
        if (p.collision() == Shape.Collision.HULL) {
            return MeshShapes.hull(
                    p.hull().stream().map(inv::transform).toList(), MeshGeometry.MESH_MARGIN);
        }
        var moved = p.mesh().transformed(inv);
        return isStatic
                ? MeshShapes.staticConcave(moved)
                : MeshShapes.concave(moved, MeshGeometry.MESH_MARGIN);
    }

    private static CollisionShape primitive(Shape s) {
        if (s instanceof Shape.Box b) {
            Vec3 half = b.size().times(0.5);
            BoxShape box = new BoxShape(Converter.toBullet(half));
            box.setMargin(margin(Math.min(half.x(), Math.min(half.y(), half.z()))));
            return box;
        }
        if (s instanceof Shape.Sphere sp) {
            return new SphereShape((float) sp.radius());
        }
        if (s instanceof Shape.Cylinder c) {
            Vec3 half = new Vec3(c.radius(), c.length() / 2, c.radius());
            CylinderShape cyl = new CylinderShape(Converter.toBullet(half));
            cyl.setMargin(margin(Math.min(c.radius(), c.length() / 2)));
            return DiscRim.of(c).map(rim -> withRim(cyl, rim)).orElse(cyl);
        }
        if (s instanceof Shape.Capsule c) {
            return new CapsuleShape((float) c.radius(), (float) (c.length() - 2 * c.radius()));
        }
        throw new IllegalArgumentException("not a primitive: " + s);
    }

    /** A disc: the cylinder and its rim spheres ({@link DiscRim}) in one compound. */
    private static CollisionShape withRim(CylinderShape cyl, DiscRim rim) {
        CompoundShape compound = new CompoundShape();
        compound.addChildShape(Converter.toBullet(Pose.IDENTITY), cyl);
        for (Vec3 centre : rim.centres()) {
            compound.addChildShape(
                    Converter.toBullet(new Pose(centre, Quat.IDENTITY)),
                    new SphereShape((float) rim.sphereRadius()));
        }
        return compound;
    }

    private static float margin(double smallestHalfExtent) {
        return (float) PhysicsBuilder.margin(smallestHalfExtent);
    }

    // ---- joints ------------------------------------------------------------------------------

    private static JBulletJoint joint(JointPlan plan, Map<String, JBulletBody> bodies) {
        JBulletBody parent = bodies.get(plan.parentBody());
        JBulletBody child = bodies.get(plan.childBody());
        Pose[] frames = PhysicsBuilder.jointFrames(plan, parent, child);
        Pose inParent = frames[0];
        Pose inChild = frames[1];
        TypedConstraint c =
                PhysicsBuilder.fixedBoth(parent, child)
                        ? null
                        : constraint(
                                plan, parent.rigidBody(), child.rigidBody(), inParent, inChild);
        if (!child.isStatic()) {
            child.rigidBody().setActivationState(CollisionObject.DISABLE_DEACTIVATION);
        }
        if (!parent.isStatic()) {
            parent.rigidBody().setActivationState(CollisionObject.DISABLE_DEACTIVATION);
        }
        return new JBulletJoint(plan, parent, child, inParent, inChild, c, child.isKinematic());
    }

    private static TypedConstraint constraint(
            JointPlan plan, RigidBody a, RigidBody b, Pose inA, Pose inB) {
        switch (plan.type()) {
            case HINGE:
                {
                    // JBullet's hinge angle is minus B's turn about A's frame z: flip z so that it
                    // reads our right-handed angle about the axis.
                    Pose flip = new Pose(Vec3.ZERO, Quat.fromAxisAngle(Vec3.X, Math.PI));
                    HingeConstraint h =
                            new AllocationFreeHinge(
                                    a,
                                    b,
                                    Converter.toBullet(inA.times(flip)),
                                    Converter.toBullet(inB.times(flip)));
                    plan.limit()
                            .ifPresent(
                                    l ->
                                            setHingeLimit(
                                                    h,
                                                    Math.toRadians(l.lower()),
                                                    Math.toRadians(l.upper())));
                    return h;
                }
            case SLIDER:
                {
                    // JBullet slides along its frame's x axis: turn x onto our z
                    Pose turn = new Pose(Vec3.ZERO, Quat.fromAxisAngle(Vec3.Y, -Math.PI / 2));
                    SliderConstraint s =
                            new SliderConstraint(
                                    a,
                                    b,
                                    Converter.toBullet(inA.times(turn)),
                                    Converter.toBullet(inB.times(turn)),
                                    true);
                    Limit l = plan.limit().orElse(null);
                    s.setLowerLinLimit(l == null ? 1f : (float) l.lower());
                    s.setUpperLinLimit(l == null ? -1f : (float) l.upper());
                    s.setLowerAngLimit(0f);
                    s.setUpperAngLimit(0f);
                    return s;
                }
            case FIXED:
                {
                    Generic6DofConstraint g =
                            new Generic6DofConstraint(
                                    a, b, Converter.toBullet(inA), Converter.toBullet(inB), true);
                    g.setLinearLowerLimit(new Vector3f());
                    g.setLinearUpperLimit(new Vector3f());
                    g.setAngularLowerLimit(new Vector3f());
                    g.setAngularUpperLimit(new Vector3f());
                    for (int axis = 0; axis < 3; axis++) {
                        // JBullet caps each angular lock at maxLimitForce = 300 (Bullet's default,
                        // meant as N·m in SI units): in our g·cm²/s² that is 3e-5 N·m, so a fixed
                        // joint let its child turn under any real load. No cap: the lock is rigid.
                        g.getRotationalLimitMotor(axis).maxLimitForce = UNCAPPED_LIMIT_FORCE;
                    }
                    return g;
                }
            case BALL:
                return new Point2PointConstraint(
                        a,
                        b,
                        Converter.toBullet(inA.position()),
                        Converter.toBullet(inB.position()));
            default:
                throw new IllegalStateException("joint type " + plan.type());
        }
    }

    /**
     * Sets hinge limits so that they engage at the true angles. JBullet compares its limits with a
     * fast atan2 approximation of the angle; passing that same approximation of our limits makes
     * the two agree at the limit. Limits beyond ±180° cannot be expressed and are left out (the
     * joint is then free).
     */
    static void setHingeLimit(HingeConstraint h, double lo, double hi) {
        if (lo < -Math.PI || hi > Math.PI) {
            return;
        }
        float flo = ScalarUtil.atan2Fast((float) Math.sin(lo), (float) Math.cos(lo));
        float fhi = ScalarUtil.atan2Fast((float) Math.sin(hi), (float) Math.cos(hi));
        if (!(fhi > flo)) {
            // JBullet ignores a limit whose ends coincide: keep a hair's width (1e-5 rad)
            fhi = flo + 1e-5f;
        }
        // softness 1: engage exactly at the limit (JBullet's default 0.9 engages at 90 %)
        h.setLimit(flo, fhi, 1.0f, 0.3f, 1.0f);
    }
}
