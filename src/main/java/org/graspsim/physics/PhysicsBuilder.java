package org.graspsim.physics;

import com.bulletphysics.collision.dispatch.CollisionDispatcher;
import com.bulletphysics.collision.dispatch.CollisionObject;
import com.bulletphysics.collision.shapes.BoxShape;
import com.bulletphysics.collision.shapes.CapsuleShape;
import com.bulletphysics.collision.shapes.CollisionShape;
import com.bulletphysics.collision.shapes.CompoundShape;
import com.bulletphysics.collision.shapes.CylinderShape;
import com.bulletphysics.collision.shapes.SphereShape;
import com.bulletphysics.dynamics.DiscreteDynamicsWorld;
import com.bulletphysics.dynamics.RigidBody;
import com.bulletphysics.dynamics.RigidBodyConstructionInfo;
import com.bulletphysics.dynamics.constraintsolver.Generic6DofConstraint;
import com.bulletphysics.dynamics.constraintsolver.HingeConstraint;
import com.bulletphysics.dynamics.constraintsolver.Point2PointConstraint;
import com.bulletphysics.dynamics.constraintsolver.SliderConstraint;
import com.bulletphysics.dynamics.constraintsolver.TypedConstraint;
import com.bulletphysics.linearmath.DefaultMotionState;
import com.bulletphysics.linearmath.ScalarUtil;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.vecmath.Vector3f;
import org.graspsim.core.InputFileException;
import org.graspsim.core.Problem;
import org.graspsim.core.math.Mat3;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;
import org.graspsim.world.AssembledWorld;
import org.graspsim.world.BodyPlan;
import org.graspsim.world.GeometrySpec;
import org.graspsim.world.JointPlan;
import org.graspsim.world.JointType;
import org.graspsim.world.Limit;
import org.graspsim.world.Shape;

/**
 * Builds a {@link PhysicsWorld} from an {@link AssembledWorld}.
 *
 * <p>Bodies: one JBullet rigid body per prototype instance with geometry. A single primitive
 * is used directly, its body frame at the primitive's centre; several blocks form a compound
 * shape whose body frame sits at the true centre of mass, along the principal axes of inertia.
 * Collision margins: {@value #MARGIN} cm, but at most a fifth of the smallest half extent, and
 * inside the shape (boxes and cylinders keep their outer size).
 *
 * <p>Joints: hinges turn about the joint axis (JBullet's hinge frame is set up so that its
 * angle has our sign), sliders move along it, fixed joints are 6-DoF constraints with every
 * axis locked, ball joints point-to-point constraints. Bodies that a joint links do not
 * collide with each other.
 */
public final class PhysicsBuilder {
    /** Default collision margin, cm (0.4 mm). */
    public static final double MARGIN = 0.04;

    private final AssembledWorld world;
    private final List<Problem> problems = new ArrayList<>();
    private java.util.Set<String> kinematicJoints = java.util.Set.of();
    private java.util.Set<String> kinematicBodies = java.util.Set.of();
    private final MeshGeometry meshes = new MeshGeometry();

    private PhysicsBuilder(AssembledWorld world) {
        this.world = world;
    }

    /**
     * Builds the physics world.
     *
     * @param world the assembled world
     * @return the physics world, ready to step
     * @throws InputFileException if something in the description cannot be built
     */
    public static PhysicsWorld build(AssembledWorld world) {
        return new PhysicsBuilder(world).run();
    }

    private PhysicsWorld run() {
        CollisionDispatcher[] dispatcher = new CollisionDispatcher[1];
        DiscreteDynamicsWorld dynamics =
                PhysicsWorld.newDynamicsWorld(world.config().gravity(), dispatcher);
        MeshShapes.registerGImpact(dispatcher[0]);
        kinematicJoints = kinematicJoints();
        kinematicBodies = kinematicBodies(kinematicJoints);
        Map<String, PhysicsBody> bodies = new LinkedHashMap<>();
        for (BodyPlan plan : world.bodies()) {
            PhysicsBody b = buildBody(plan);
            if (b != null) {
                bodies.put(plan.name(), b);
            }
        }
        Map<String, PhysicsJoint> joints = new LinkedHashMap<>();
        if (problems.isEmpty()) {
            for (JointPlan plan : world.joints()) {
                joints.put(plan.name(), buildJoint(plan, bodies));
            }
        }
        if (!problems.isEmpty()) {
            throw new InputFileException(problems);
        }
        for (PhysicsBody b : bodies.values()) {
            dynamics.addRigidBody(b.rigidBody());
        }
        for (PhysicsJoint j : joints.values()) {
            if (j.constraint() != null) {
                // the one place where collision pairs are filtered (world.CollisionFilter)
                dynamics.addConstraint(j.constraint(),
                        world.collisionFilter().excludes(j.plan()));
            }
        }
        return new PhysicsWorld(dynamics, dispatcher[0], bodies, joints,
                world.config().iterations());
    }

    // ---- kinematic chains (thesis 6.4.2, 6.5) ----------------------------------------------

    /** Joints driven by a kinematic motor. */
    private java.util.Set<String> kinematicJoints() {
        java.util.Set<String> out = new java.util.LinkedHashSet<>();
        for (org.graspsim.world.DevicePlan d : world.devices()) {
            if (d.spec().type().equals("kinematicmotor")) {
                String j = d.joints().getOrDefault("joint", d.joints().get("connector"));
                if (j != null) {
                    out.add(j);
                }
            }
        }
        return out;
    }

    /**
     * Bodies moved by forward kinematics: the child of every kinematic joint, and whatever a
     * fixed joint carries on a kinematic body (the hand's forearm on the arm's flange).
     */
    private java.util.Set<String> kinematicBodies(java.util.Set<String> joints) {
        java.util.Set<String> out = new java.util.LinkedHashSet<>();
        boolean changed = true;
        while (changed) {
            changed = false;
            for (JointPlan j : world.joints()) {
                boolean carried = joints.contains(j.name())
                        || (j.type() == JointType.FIXED && out.contains(j.parentBody()));
                if (carried && !isStaticBody(j.childBody()) && out.add(j.childBody())) {
                    changed = true;
                }
            }
        }
        return out;
    }

    private boolean isStaticBody(String name) {
        return world.body(name).map(BodyPlan::isStatic).orElse(false);
    }

    // ---- bodies ------------------------------------------------------------------------------

    private PhysicsBody buildBody(BodyPlan plan) {
        List<GeometrySpec> geometries = plan.prototype().geometries();
        boolean isStatic = plan.isStatic();
        java.util.Optional<org.graspsim.world.Inertial> given = plan.prototype().inertial();
        boolean massless = given.isEmpty() && geometries.stream().anyMatch(g -> !(g.mass() > 0));
        if (!isStatic && massless) {
            problems.add(new Problem(plan.where(), "body '" + plan.name() + "' is dynamic but a"
                    + " geometry of prototype '" + plan.prototype().name() + "' has no mass;"
                    + " give every <geometry> a <mass> in g, or make the prototype static"));
            return null;
        }
        List<BodyMass.Part> parts = new ArrayList<>();
        List<MeshGeometry.Prepared> prepared = new ArrayList<>();
        List<MeshInfo> meshInfo = new ArrayList<>();
        for (GeometrySpec g : geometries) {
            if (g.shape() instanceof Shape.Mesh) {
                MeshGeometry.Prepared p = prepareMesh(g, isStatic);
                if (p == null) {
                    return null;
                }
                prepared.add(p);
                parts.add(p.part());
                meshInfo.add(p.info());
            } else {
                prepared.add(null);
                parts.add(BodyMass.Part.of(g.mass(), g.pose(), Vec3.ZERO,
                        Mat3.diagonal(BodyMass.primitiveInertia(g.shape(), g.mass()))));
            }
        }
        BodyMass mass = given.isPresent() ? BodyMass.of(given.get())
                : massless ? new BodyMass(0, Vec3.ZERO, Mat3.ZERO, Vec3.ZERO, Quat.IDENTITY)
                : BodyMass.combine(parts);
        Pose frame;
        CollisionShape shape;
        Vec3 inertia;
        boolean noContact = false;
        if (geometries.size() == 1 && prepared.get(0) == null && given.isEmpty()) {
            // a single primitive: its own frame is principal
            GeometrySpec g = geometries.get(0);
            frame = g.pose();
            shape = primitive(g.shape());
            inertia = massless ? Vec3.ZERO : BodyMass.primitiveInertia(g.shape(), g.mass());
        } else {
            frame = massless ? Pose.IDENTITY : new Pose(mass.centreOfMass(), mass.principalFrame());
            inertia = mass.principalMoments();
            if (geometries.isEmpty()) {
                // mass without geometry (a URDF link with only an inertial): a small sphere
                // that takes part in no contact
                shape = new SphereShape(0.1f);
                noContact = true;
            } else if (geometries.size() == 1 && prepared.get(0) != null) {
                // a single mesh: its points go straight into the body frame
                shape = MeshGeometry.shape(prepared.get(0),
                        geometries.get(0).pose().inverse().times(frame), isStatic);
            } else {
                CompoundShape compound = new CompoundShape();
                for (int i = 0; i < geometries.size(); i++) {
                    GeometrySpec g = geometries.get(i);
                    CollisionShape child = prepared.get(i) == null ? primitive(g.shape())
                            : MeshGeometry.shape(prepared.get(i), Pose.IDENTITY, isStatic);
                    compound.addChildShape(Converter.toBullet(frame.inverse().times(g.pose())),
                            child);
                }
                shape = compound;
            }
        }
        Pose start = plan.pose().times(frame);
        boolean kinematic = kinematicBodies.contains(plan.name());
        float m = isStatic || kinematic ? 0f : (float) mass.mass();
        RigidBodyConstructionInfo info = new RigidBodyConstructionInfo(m,
                new DefaultMotionState(Converter.toBullet(start)), shape,
                isStatic || kinematic ? new Vector3f() : Converter.toBullet(inertia));
        info.friction = (float) plan.prototype().material().friction();
        info.restitution = (float) plan.prototype().material().restitution();
        RigidBody rb = new RigidBody(info);
        rb.setWorldTransform(Converter.toBullet(start));
        if (noContact) {
            rb.setCollisionFlags(rb.getCollisionFlags()
                    | com.bulletphysics.collision.dispatch.CollisionFlags.NO_CONTACT_RESPONSE);
        }
        if (kinematic) {
            rb.setCollisionFlags(rb.getCollisionFlags()
                    | com.bulletphysics.collision.dispatch.CollisionFlags.KINEMATIC_OBJECT);
            rb.setActivationState(CollisionObject.DISABLE_DEACTIVATION);
        }
        PhysicsBody body = new PhysicsBody(plan, rb, mass, frame, kinematic, meshInfo);
        rb.setUserPointer(body);
        return body;
    }

    private MeshGeometry.Prepared prepareMesh(GeometrySpec g, boolean isStatic) {
        try {
            return meshes.prepare(g, isStatic);
        } catch (InputFileException e) {
            problems.add(new Problem(g.where(), "cannot use mesh file "
                    + ((Shape.Mesh) g.shape()).file() + ":"));
            problems.addAll(e.problems());
            return null;
        } catch (IllegalArgumentException e) {
            problems.add(new Problem(g.where(), "mesh " + ((Shape.Mesh) g.shape()).file()
                    + " cannot be used: " + e.getMessage()));
            return null;
        }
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
            return cyl;
        }
        if (s instanceof Shape.Capsule c) {
            return new CapsuleShape((float) c.radius(), (float) (c.length() - 2 * c.radius()));
        }
        throw new IllegalArgumentException("not a primitive: " + s);
    }

    private static float margin(double smallestHalfExtent) {
        return (float) Math.min(MARGIN, smallestHalfExtent / 5);
    }

    // ---- joints ------------------------------------------------------------------------------

    private PhysicsJoint buildJoint(JointPlan plan, Map<String, PhysicsBody> bodies) {
        PhysicsBody parent = bodies.get(plan.parentBody());
        PhysicsBody child = bodies.get(plan.childBody());
        Pose jointFrame = jointFrame(plan);
        Pose inParent = parent.pose().inverse().times(jointFrame);
        // the child was placed turned by the initial position, so the frame it carries is the
        // joint frame turned with it
        Pose inChild = child.pose().inverse().times(jointFrame).times(initialMove(plan));
        boolean kinematic = child.isKinematic();
        boolean fixedBoth = (parent.isStatic() || parent.isKinematic())
                && (child.isStatic() || child.isKinematic());
        TypedConstraint c = fixedBoth ? null
                : constraint(plan, parent.rigidBody(), child.rigidBody(), inParent, inChild);
        if (!child.isStatic()) {
            child.rigidBody().setActivationState(CollisionObject.DISABLE_DEACTIVATION);
        }
        if (!parent.isStatic()) {
            parent.rigidBody().setActivationState(CollisionObject.DISABLE_DEACTIVATION);
        }
        return new PhysicsJoint(plan, parent, child, inParent, inChild, c, kinematic);
    }

    /** The initial position as a move in the joint frame (z the axis). */
    private static Pose initialMove(JointPlan plan) {
        return switch (plan.type()) {
            case HINGE -> new Pose(Vec3.ZERO, Quat.fromAxisAngleDegrees(Vec3.Z, plan.initial()));
            case SLIDER -> Pose.of(new Vec3(0, 0, plan.initial()));
            default -> Pose.IDENTITY;
        };
    }

    /** The connector frame turned so that its z axis is the joint axis. */
    static Pose jointFrame(JointPlan plan) {
        Pose f = plan.frame();
        Vec3 z = f.transformVector(Vec3.Z);
        Quat turn = Quat.fromTo(z, plan.axis());
        return new Pose(f.position(), turn.times(f.rotation()).normalized());
    }

    private static TypedConstraint constraint(JointPlan plan, RigidBody a, RigidBody b,
            Pose inA, Pose inB) {
        switch (plan.type()) {
            case HINGE: {
                // JBullet's hinge angle is minus B's turn about A's frame z: flip z so that it
                // reads our right-handed angle about the axis.
                Pose flip = new Pose(Vec3.ZERO, Quat.fromAxisAngle(Vec3.X, Math.PI));
                HingeConstraint h = new HingeConstraint(a, b, Converter.toBullet(inA.times(flip)),
                        Converter.toBullet(inB.times(flip)));
                plan.limit().ifPresent(l -> setHingeLimit(h, Math.toRadians(l.lower()),
                        Math.toRadians(l.upper())));
                return h;
            }
            case SLIDER: {
                // JBullet slides along its frame's x axis: turn x onto our z
                Pose turn = new Pose(Vec3.ZERO, Quat.fromAxisAngle(Vec3.Y, -Math.PI / 2));
                SliderConstraint s = new SliderConstraint(a, b, Converter.toBullet(inA.times(turn)),
                        Converter.toBullet(inB.times(turn)), true);
                Limit l = plan.limit().orElse(null);
                s.setLowerLinLimit(l == null ? 1f : (float) l.lower());
                s.setUpperLinLimit(l == null ? -1f : (float) l.upper());
                s.setLowerAngLimit(0f);
                s.setUpperAngLimit(0f);
                return s;
            }
            case FIXED: {
                Generic6DofConstraint g = new Generic6DofConstraint(a, b, Converter.toBullet(inA),
                        Converter.toBullet(inB), true);
                g.setLinearLowerLimit(new Vector3f());
                g.setLinearUpperLimit(new Vector3f());
                g.setAngularLowerLimit(new Vector3f());
                g.setAngularUpperLimit(new Vector3f());
                return g;
            }
            case BALL:
                return new Point2PointConstraint(a, b, Converter.toBullet(inA.position()),
                        Converter.toBullet(inB.position()));
            default:
                throw new IllegalStateException("joint type " + plan.type());
        }
    }

    /**
     * Sets hinge limits so that they engage at the true angles. JBullet compares its limits with
     * a fast atan2 approximation of the angle; passing that same approximation of our limits
     * makes the two agree at the limit. Limits beyond ±180° cannot be expressed and are left
     * out (the joint is then free).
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
