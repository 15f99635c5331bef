package org.graspsim.kinematics;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;
import org.graspsim.world.JointPlan;
import org.graspsim.world.JointType;

/**
 * Damped least squares inverse kinematics for any chain of a {@link KinematicTree} (Wampler
 * 1986; Buss, "Introduction to inverse kinematics", eq. 11): {@code Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e}
 * with the 6×n geometric Jacobian {@code J} and the pose error {@code e} (position in cm,
 * orientation as a rotation vector weighted by {@link #ROTATION_WEIGHT} cm/rad). Where the
 * chain has more than six joints (the arm and the hand's wrist) the redundancy pulls every joint
 * towards a preferred configuration in the null space, {@code (I − J⁺J) · k (q_pref − q)}.
 * Joints are clamped to their limits after every step, so the answer is always within them: a
 * target out of reach ends at a (local) nearest reachable pose.
 */
public final class DampedLeastSquares {
    /** Weight of orientation errors against position errors: cm per radian. */
    public static final double ROTATION_WEIGHT = 10;
    /** damping λ, cm */
    private static final double DAMPING = 0.05;
    /** the largest weighted error one iteration aims to remove, cm */
    private static final double MAX_STEP = 3;
    /** gain of the null-space pull towards the preferred configuration, per iteration */
    private static final double NULL_GAIN = 0.1;

    private final KinematicTree tree;
    private final String body;
    private final List<JointPlan> joints;

    /**
     * A solver for one body moved by some joints.
     *
     * @param tree the world's kinematics
     * @param body the body to place (full name)
     * @param joints the hinge or slider joints to vary (full plans, any order)
     */
    public DampedLeastSquares(KinematicTree tree, String body, List<JointPlan> joints) {
        this.tree = tree;
        this.body = body;
        this.joints = List.copyOf(joints);
    }

    /**
     * Moves the joints from a start configuration towards the target.
     *
     * @param target the body's target pose (world, cm)
     * @param start every joint's start position (degrees or cm); also the preferred
     *     configuration for the redundancy
     * @param iterations the most iterations
     * @param tolerance stop when the weighted error falls below this (cm)
     * @return the configuration reached (a copy of start with the varied joints changed)
     */
    public Map<String, Double> solve(Pose target, Map<String, Double> start, int iterations,
            double tolerance) {
        Map<String, Double> q = new HashMap<>(start);
        int n = joints.size();
        for (int it = 0; it < iterations; it++) {
            Pose cur = tree.pose(body, q);
            double[] e = error(target, cur);
            if (norm(e) < tolerance) {
                break;
            }
            double en = norm(e);
            if (en > MAX_STEP) { // clamped error (Buss 2004, sec. 7): small steps stay linear
                for (int r = 0; r < 6; r++) {
                    e[r] *= MAX_STEP / en;
                }
            }
            double[][] jac = jacobian(q, cur.position());
            double[][] a = new double[6][6];
            for (int r = 0; r < 6; r++) {
                for (int c = 0; c < 6; c++) {
                    double s = 0;
                    for (int k = 0; k < n; k++) {
                        s += jac[r][k] * jac[c][k];
                    }
                    a[r][c] = s + (r == c ? DAMPING * DAMPING : 0);
                }
            }
            double[] y = LinearSolve.solve(a, e);
            double[] dq = new double[n];
            for (int k = 0; k < n; k++) {
                for (int r = 0; r < 6; r++) {
                    dq[k] += jac[r][k] * y[r];
                }
            }
            if (n > 6) {
                addNullSpacePull(dq, jac, a, q, start);
            }
            for (int k = 0; k < n; k++) {
                JointPlan j = joints.get(k);
                double step = j.type() == JointType.HINGE ? Math.toDegrees(dq[k]) : dq[k];
                q.put(j.name(), clamp(j, q.getOrDefault(j.name(), j.initial()) + step));
            }
        }
        return q;
    }

    /** dq += (I − J⁺J) z with z = k (q_pref − q) in radians, J⁺ = Jᵀ(JJᵀ+λ²I)⁻¹. */
    private void addNullSpacePull(double[] dq, double[][] jac, double[][] a,
            Map<String, Double> q, Map<String, Double> pref) {
        int n = joints.size();
        double[] z = new double[n];
        for (int k = 0; k < n; k++) {
            JointPlan j = joints.get(k);
            double d = pref.getOrDefault(j.name(), j.initial())
                    - q.getOrDefault(j.name(), j.initial());
            z[k] = NULL_GAIN * (j.type() == JointType.HINGE ? Math.toRadians(d) : d);
        }
        double[] jz = new double[6];
        for (int r = 0; r < 6; r++) {
            for (int k = 0; k < n; k++) {
                jz[r] += jac[r][k] * z[k];
            }
        }
        double[] y = LinearSolve.solve(a, jz);
        for (int k = 0; k < n; k++) {
            double back = 0;
            for (int r = 0; r < 6; r++) {
                back += jac[r][k] * y[r];
            }
            dq[k] += z[k] - back;
        }
    }

    private double[][] jacobian(Map<String, Double> q, Vec3 end) {
        double[][] jac = new double[6][joints.size()];
        for (int k = 0; k < joints.size(); k++) {
            JointPlan j = joints.get(k);
            KinematicTree.Axis ax = tree.axis(j.name(), q);
            Vec3 w = ax.direction();
            Vec3 v = j.type() == JointType.HINGE ? w.cross(end.minus(ax.pivot())) : w;
            Vec3 rot = j.type() == JointType.HINGE ? w.times(ROTATION_WEIGHT) : Vec3.ZERO;
            jac[0][k] = v.x();
            jac[1][k] = v.y();
            jac[2][k] = v.z();
            jac[3][k] = rot.x();
            jac[4][k] = rot.y();
            jac[5][k] = rot.z();
        }
        return jac;
    }

    /**
     * The weighted pose error: position (cm) and orientation (rotation vector × {@link
     * #ROTATION_WEIGHT}), both in the world frame.
     */
    static double[] error(Pose target, Pose cur) {
        Vec3 dp = target.position().minus(cur.position());
        Vec3 dr = rotationVector(target.rotation().times(cur.rotation().inverse()))
                .times(ROTATION_WEIGHT);
        return new double[] {dp.x(), dp.y(), dp.z(), dr.x(), dr.y(), dr.z()};
    }

    /**
     * The rotation vector (axis × angle, radians) of a rotation, angle in [0, π].
     *
     * @param r the rotation
     * @return its rotation vector
     */
    static Vec3 rotationVector(Quat r) {
        Quat c = r.canonical();
        double s = Math.sqrt(c.x() * c.x() + c.y() * c.y() + c.z() * c.z());
        if (s < 1e-12) {
            return new Vec3(2 * c.x(), 2 * c.y(), 2 * c.z());
        }
        double angle = 2 * Math.atan2(s, c.w());
        return new Vec3(c.x(), c.y(), c.z()).times(angle / s);
    }

    private static double norm(double[] e) {
        double s = 0;
        for (double v : e) {
            s += v * v;
        }
        return Math.sqrt(s);
    }

    static double clamp(JointPlan j, double v) {
        return j.limit().map(l -> Math.max(l.lower(), Math.min(l.upper(), v))).orElse(v);
    }
}
