package org.graspsim.physics.bullet3;

import com.jme3.bullet.collision.shapes.infos.IndexedMesh;
import com.jme3.bullet.objects.PhysicsSoftBody;
import com.jme3.bullet.objects.infos.Sbcp;
import com.jme3.bullet.objects.infos.SoftBodyConfig;
import com.jme3.bullet.util.NativeSoftBodyUtil;
import com.jme3.math.Vector3f;
import java.nio.FloatBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Vec3;
import org.graspsim.mesh.TriangleMesh;
import org.graspsim.physics.BodyLayout;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.physics.SoftBodyMesh;
import org.graspsim.world.SoftBodySpec;

/**
 * A soft body on Bullet 3 (issue 19): one {@link PhysicsSoftBody} whose nodes are the vertices of
 * the rest membrane ({@link SoftBodyMesh}) placed at the body's start pose, its links the
 * membrane's edges, its faces the triangles. The parameters map as {@link SoftBodySpec} says: the
 * gas p·V = p0·V0 (p0 in g/(cm·s²), V0 Bullet's volume of the membrane as built, cm³) is applied by
 * graspsim before every step ({@link #applyGas}: the exact gradient of the enclosed volume, not
 * Bullet's kPR), kLST, kDP, kVC, position iterations; the mass (g) is spread evenly over the nodes;
 * its contact friction with rigid bodies is Bullet's kDF = the material's friction coefficient
 * capped at 1 (Bullet's range), combined by Bullet as kDF·μ of the rigid body.
 *
 * <p>Its {@link #pose()} is the nodes' centre of mass with the start orientation (a membrane has no
 * orientation of its own); its linear velocity is the mean node velocity, its angular velocity the
 * one of the best rigid motion (I⁻¹·L about the centre). The deformed shape is {@link
 * #deformedMesh()}.
 */
final class Bullet3SoftBody extends PhysicsBody {
    private final PhysicsSoftBody soft;
    private final TriangleMesh rest;
    private final Pose start;
    private final float restVolume;
    private final int nodes;

    /** p0·V0 of the gas, g·cm²/s² (p = gasConstant / V) */
    private final double gasConstant;

    private final FloatBuffer locations;
    private final FloatBuffer velocities;
    private boolean stale = true;

    Bullet3SoftBody(BodyLayout layout, SoftBodySpec spec) {
        super(layout);
        this.start = layout.start();
        this.rest = SoftBodyMesh.of(layout.parts().get(0), spec.subdivisions());
        TriangleMesh placed = rest.transformed(start);
        Vector3f[] points = new Vector3f[placed.vertexCount()];
        for (int i = 0; i < points.length; i++) {
            points[i] = Jme.vector(placed.vertex(i));
        }
        int[] indices = new int[placed.triangleCount() * 3];
        for (int t = 0; t < placed.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                indices[t * 3 + k] = placed.corner(t, k);
            }
        }
        soft = new PhysicsSoftBody();
        NativeSoftBodyUtil.appendFromNativeMesh(new IndexedMesh(points, indices), soft);
        nodes = soft.countNodes();
        if (nodes != points.length) {
            throw new IllegalStateException(
                    "soft body '"
                            + name()
                            + "': Bullet made "
                            + nodes
                            + " nodes of "
                            + points.length
                            + " vertices");
        }
        restVolume = soft.volume();
        if (!(restVolume > 0)) {
            throw new IllegalArgumentException(
                    "soft body '"
                            + name()
                            + "': its membrane"
                            + " encloses no volume ("
                            + restVolume
                            + " cm³); it must be a closed mesh"
                            + " with outward-facing triangles");
        }
        soft.getSoftMaterial().setLinearStiffness((float) spec.stiffness());
        SoftBodyConfig c = soft.getSoftConfig();
        // the gas is graspsim's (applyGas), not Bullet's kPR: see the class comment
        c.set(Sbcp.Pressure, 0f);
        gasConstant = spec.pressure() * SoftBodySpec.KPA * restVolume;
        c.set(Sbcp.Damping, (float) spec.damping());
        c.set(Sbcp.VolumeConservation, (float) spec.volume());
        c.set(Sbcp.DynamicFriction, (float) Math.min(1, layout.material().friction()));
        c.setPositionIterations(spec.iterations());
        soft.setMass((float) layout.mass().mass());
        soft.setUserObject(this);
        locations = direct(3 * nodes);
        velocities = direct(3 * nodes);
    }

    /** Libbulletjme copies nodes through direct buffers only. */
    private static FloatBuffer direct(int floats) {
        return java.nio.ByteBuffer.allocateDirect(4 * floats)
                .order(java.nio.ByteOrder.nativeOrder())
                .asFloatBuffer();
    }

    /**
     * Applies the gas's forces for the coming step: f_i = p·∂V/∂x_i with p = p0·V0/V (an ideal gas
     * at constant temperature), V = (1/6)·Σ x_a·(x_b × x_c) over the membrane's triangles, so
     * ∂V/∂x_a = (1/6)·Σ x_b × x_c over the triangles (a, b, c) at node a. These are the forces of
     * the gas's potential −p0·V0·ln V: they do the work p·dV, and they sum to zero exactly (V does
     * not change under a translation), so a soft body on its own does not drift.
     *
     * <p>Bullet's own pressure (kPR, left at 0 here) pushes node i with p·A_i along its normal, A_i
     * the node's share of the rest area; those forces do not sum to zero once the membrane is
     * deformed, which made a resting ball creep over a table at about 1.5 cm/s.
     */
    void applyGas() {
        if (gasConstant == 0) {
            return;
        }
        float[] x = nodeLocations();
        double[] g = new double[3 * nodes];
        double six = 0; // 6·V
        for (int t = 0; t < rest.triangleCount(); t++) {
            int a = 3 * rest.corner(t, 0);
            int b = 3 * rest.corner(t, 1);
            int c = 3 * rest.corner(t, 2);
            six += dotCross(x, a, b, c);
            cross(x, b, c, g, a);
            cross(x, c, a, g, b);
            cross(x, a, b, g, c);
        }
        if (!(six > 0)) {
            return; // turned inside out: no gas force rather than a wrong one
        }
        double p = gasConstant / (six / 6);
        Vector3f f = new Vector3f();
        for (int i = 0; i < nodes; i++) {
            f.set(
                    (float) (p * g[3 * i] / 6),
                    (float) (p * g[3 * i + 1] / 6),
                    (float) (p * g[3 * i + 2] / 6));
            soft.applyForce(f, i);
        }
    }

    /** x_a·(x_b × x_c). */
    private static double dotCross(float[] x, int a, int b, int c) {
        double cx = (double) x[b + 1] * x[c + 2] - (double) x[b + 2] * x[c + 1];
        double cy = (double) x[b + 2] * x[c] - (double) x[b] * x[c + 2];
        double cz = (double) x[b] * x[c + 1] - (double) x[b + 1] * x[c];
        return x[a] * cx + x[a + 1] * cy + x[a + 2] * cz;
    }

    /** g[at..] += x_b × x_c. */
    private static void cross(float[] x, int b, int c, double[] g, int at) {
        g[at] += (double) x[b + 1] * x[c + 2] - (double) x[b + 2] * x[c + 1];
        g[at + 1] += (double) x[b + 2] * x[c] - (double) x[b] * x[c + 2];
        g[at + 2] += (double) x[b] * x[c + 1] - (double) x[b + 1] * x[c];
    }

    PhysicsSoftBody softBody() {
        return soft;
    }

    /** The membrane's volume as built, cm³ (V0 of kPR = p0·V0). */
    float restVolume() {
        return restVolume;
    }

    /** Forgets what was read (after a step or a restore). */
    void stale() {
        stale = true;
    }

    private void read() {
        if (stale) {
            soft.copyLocations(locations);
            soft.copyVelocities(velocities);
            stale = false;
        }
    }

    /** The node positions, world frame, cm: x0 y0 z0 x1 ... (a copy). */
    float[] nodeLocations() {
        read();
        float[] out = new float[3 * nodes];
        locations.get(0, out);
        return out;
    }

    /** The node velocities, world frame, cm/s (a copy). */
    float[] nodeVelocities() {
        read();
        float[] out = new float[3 * nodes];
        velocities.get(0, out);
        return out;
    }

    /**
     * The membrane as it is now.
     *
     * @return the rest mesh's triangles on the current node positions, world frame, cm
     */
    @Override
    public Optional<TriangleMesh> deformedMesh() {
        float[] x = nodeLocations();
        List<Vec3> v = new ArrayList<>(nodes);
        for (int i = 0; i < nodes; i++) {
            v.add(new Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]));
        }
        int[] tri = new int[rest.triangleCount() * 3];
        for (int t = 0; t < rest.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                tri[t * 3 + k] = rest.corner(t, k);
            }
        }
        return Optional.of(TriangleMesh.of(v, tri));
    }

    /**
     * The enclosed volume now, as Bullet computes it for the pressure.
     *
     * @return cm³
     */
    @Override
    public java.util.OptionalDouble softVolume() {
        return java.util.OptionalDouble.of(soft.volume());
    }

    private Vec3 centre() {
        float[] x = nodeLocations();
        double sx = 0;
        double sy = 0;
        double sz = 0;
        for (int i = 0; i < nodes; i++) {
            sx += x[3 * i];
            sy += x[3 * i + 1];
            sz += x[3 * i + 2];
        }
        return new Vec3(sx / nodes, sy / nodes, sz / nodes);
    }

    @Override
    protected void moveKinematic(Pose pose) {
        throw new IllegalStateException("soft body '" + name() + "' cannot be kinematic");
    }

    @Override
    public Pose pose() {
        return new Pose(centre(), start.rotation());
    }

    @Override
    public boolean isFinite() {
        for (float f : nodeLocations()) {
            if (!Float.isFinite(f)) {
                return false;
            }
        }
        for (float f : nodeVelocities()) {
            if (!Float.isFinite(f)) {
                return false;
            }
        }
        return true;
    }

    @Override
    public Vec3 linearVelocity() {
        float[] v = nodeVelocities();
        double sx = 0;
        double sy = 0;
        double sz = 0;
        for (int i = 0; i < nodes; i++) {
            sx += v[3 * i];
            sy += v[3 * i + 1];
            sz += v[3 * i + 2];
        }
        return new Vec3(sx / nodes, sy / nodes, sz / nodes);
    }

    /** ω = I⁻¹·L of the nodes about their centre (equal node masses). */
    @Override
    public Vec3 angularVelocity() {
        float[] x = nodeLocations();
        float[] v = nodeVelocities();
        Vec3 c = centre();
        Vec3 vc = linearVelocity();
        double[][] inertia = new double[3][3];
        Vec3 l = Vec3.ZERO;
        for (int i = 0; i < nodes; i++) {
            Vec3 r = new Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]).minus(c);
            Vec3 u = new Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]).minus(vc);
            l = l.plus(r.cross(u));
            double[] rr = {r.x(), r.y(), r.z()};
            double r2 = r.dot(r);
            for (int a = 0; a < 3; a++) {
                for (int b = 0; b < 3; b++) {
                    inertia[a][b] += (a == b ? r2 : 0) - rr[a] * rr[b];
                }
            }
        }
        return solve(inertia, l);
    }

    /** Solves m·w = b by Cramer's rule; zero when m is singular. */
    private static Vec3 solve(double[][] m, Vec3 b) {
        double det =
                det(
                        m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1],
                        m[2][2]);
        if (!(Math.abs(det) > 1e-12)) {
            return Vec3.ZERO;
        }
        double x = det(b.x(), m[0][1], m[0][2], b.y(), m[1][1], m[1][2], b.z(), m[2][1], m[2][2]);
        double y = det(m[0][0], b.x(), m[0][2], m[1][0], b.y(), m[1][2], m[2][0], b.z(), m[2][2]);
        double z = det(m[0][0], m[0][1], b.x(), m[1][0], m[1][1], b.y(), m[2][0], m[2][1], b.z());
        return new Vec3(x / det, y / det, z / det);
    }

    private static double det(
            double a,
            double b,
            double c,
            double d,
            double e,
            double f,
            double g,
            double h,
            double i) {
        return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
    }

    /** Every node moves as the rigid motion (linear at the centre, angular about it). */
    @Override
    public void setVelocities(Vec3 linear, Vec3 angular) {
        float[] x = nodeLocations();
        Vec3 c = centre();
        float[] v = new float[3 * nodes];
        for (int i = 0; i < nodes; i++) {
            Vec3 r = new Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]).minus(c);
            Vec3 u = linear.plus(angular.cross(r));
            v[3 * i] = (float) u.x();
            v[3 * i + 1] = (float) u.y();
            v[3 * i + 2] = (float) u.z();
        }
        restoreVelocities(v);
    }

    /** Sets every node's velocity, cm/s. */
    void restoreVelocities(float[] v) {
        FloatBuffer b = direct(v.length);
        b.put(0, v);
        soft.setVelocities(b);
        soft.activate(true);
        stale = true;
    }

    /**
     * A torque about the centre as node forces f_i = (τ × r_i)/Σ|r_i|² (their moment about the
     * centre is τ for a membrane symmetric about it; their sum is zero when the centre is the
     * nodes' mean).
     */
    @Override
    protected void applyTorque(Vec3 torque) {
        float[] x = nodeLocations();
        Vec3 c = centre();
        double sum = 0;
        Vec3[] r = new Vec3[nodes];
        for (int i = 0; i < nodes; i++) {
            r[i] = new Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]).minus(c);
            sum += r[i].dot(r[i]);
        }
        if (!(sum > 0)) {
            return;
        }
        for (int i = 0; i < nodes; i++) {
            soft.applyForce(Jme.vector(torque.cross(r[i]).times(1 / sum)), i);
        }
        soft.activate(true);
    }

    @Override
    protected boolean divergedBeyond(double bound) {
        for (float f : nodeLocations()) {
            if (!(Math.abs(f) < bound)) {
                return true;
            }
        }
        return false;
    }

    int nodeCount() {
        return nodes;
    }
}
