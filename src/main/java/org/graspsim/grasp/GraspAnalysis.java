package org.graspsim.grasp;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.graspsim.core.math.Vec3;

/**
 * Builds the grasp wrench space of a set of contacts and evaluates its qualities.
 *
 * <p>Contact i at p_i with inward normal n_i and friction μ_i contributes the edge wrenches {@code
 * w_ij = (f_ij, (p_i − c) × f_ij / ρ)} of its linearised friction cone ({@link FrictionCone}), with
 * c the object's centre of mass and ρ its characteristic length (GraspIt's maximum radius from the
 * centre of mass), which makes the qualities independent of scale. The L1 space is the convex hull
 * of all edge wrenches, the L∞ space the hull of the Minkowski sum of the sets {0, w_i1..w_im}
 * (Ferrari &amp; Canny 1992).
 *
 * <p>The L∞ sum has (m+1)^n points; it is built contact by contact, keeping only the hull vertices
 * of each partial sum once it spans 6 dimensions, and it is refused (epsilon NaN with a note) when
 * a partial sum before that reduction would exceed {@code linfCap} points. The cap exists because
 * Minkowski sums have many facets: 6 contacts with 4 edges reach 2 030 points whose hull has about
 * 10⁵ simplicial facets (seconds); the default {@value #DEFAULT_LINF_CAP} admits 4 contacts with 8
 * edges. L1 has no cap.
 *
 * <p>The epsilons come from {@link WrenchSpaceEpsilon} (the signed distance of the origin to the
 * wrench space's boundary, by Wolfe's nearest point and an expanding polytope that builds only the
 * facets near the origin): 20 contacts × 8 edges take a fraction of a millisecond, where their full
 * hull has about 16 000 facets. The volume needs the full hull ({@link ConvexHullNd}, tens of
 * milliseconds for such a grasp) and is computed only when asked for.
 */
public final class GraspAnalysis {
    /** the default cap on the points of an L∞ partial Minkowski sum */
    public static final int DEFAULT_LINF_CAP = 5_000;

    /** the wrench space's dimension */
    public static final int DIM = 6;

    /** partial sums larger than this are reduced to their hull vertices (when 6-D) */
    private static final int REDUCE_ABOVE = 256;

    private final int edges;
    private final boolean linf;
    private final int linfCap;
    private final boolean volume;

    /** the epsilon's workspace (its arrays reused between evaluations; guarded by itself) */
    private final WrenchSpaceEpsilon workspace = new WrenchSpaceEpsilon();

    /**
     * An analysis with the L1 volume.
     *
     * @param edges friction cone edges per contact, {@value FrictionCone#MIN_EDGES}..{@value
     *     FrictionCone#MAX_EDGES}
     * @param linf whether to compute the L∞ epsilon too
     * @param linfCap the largest L∞ partial Minkowski sum, points (&ge; 1)
     */
    public GraspAnalysis(int edges, boolean linf, int linfCap) {
        this(edges, linf, linfCap, true);
    }

    /**
     * An analysis.
     *
     * @param edges friction cone edges per contact, {@value FrictionCone#MIN_EDGES}..{@value
     *     FrictionCone#MAX_EDGES}
     * @param linf whether to compute the L∞ epsilon too
     * @param linfCap the largest L∞ partial Minkowski sum, points (&ge; 1)
     * @param volume whether to compute the L1 volume (builds the full hull: slow for many
     *     contacts); without it the volume is NaN and the facet count 0
     */
    public GraspAnalysis(int edges, boolean linf, int linfCap, boolean volume) {
        FrictionCone.checkEdges(edges);
        if (linfCap < 1) {
            throw new IllegalArgumentException("L-infinity cap must be >= 1, got " + linfCap);
        }
        this.edges = edges;
        this.linf = linf;
        this.linfCap = linfCap;
        this.volume = volume;
    }

    /**
     * @return whether the L1 volume is computed
     */
    public boolean computesVolume() {
        return volume;
    }

    /**
     * The default analysis: 8 edges, L∞ with the default cap.
     *
     * @return the analysis
     */
    public static GraspAnalysis standard() {
        return new GraspAnalysis(FrictionCone.DEFAULT_EDGES, true, DEFAULT_LINF_CAP);
    }

    /**
     * @return the friction cone edges per contact
     */
    public int edges() {
        return edges;
    }

    /**
     * The edge wrenches of each contact.
     *
     * @param contacts the contacts
     * @param centreOfMass the object's centre of mass, world frame, cm
     * @param rho the characteristic length, cm (&gt; 0)
     * @return per contact its wrenches (one for a frictionless contact, m otherwise)
     */
    public List<double[][]> wrenches(List<GraspContact> contacts, Vec3 centreOfMass, double rho) {
        if (!(rho > 0) || !Double.isFinite(rho)) {
            throw new IllegalArgumentException("characteristic length must be > 0 cm, got " + rho);
        }
        List<double[][]> out = new ArrayList<>(contacts.size());
        for (GraspContact c : contacts) {
            List<Vec3> fs = FrictionCone.edges(c.normal(), c.mu(), edges);
            out.add(wrenchesOf(c.point().minus(centreOfMass), fs, rho));
        }
        return out;
    }

    /**
     * Wrenches of given edge forces at a lever arm.
     *
     * @param arm contact point minus centre of mass, cm
     * @param forces the edge forces
     * @param rho the characteristic length, cm
     * @return one 6-vector per force
     */
    public static double[][] wrenchesOf(Vec3 arm, List<Vec3> forces, double rho) {
        double[][] w = new double[forces.size()][];
        for (int j = 0; j < w.length; j++) {
            Vec3 f = forces.get(j);
            Vec3 t = arm.cross(f).times(1 / rho);
            w[j] = new double[] {f.x(), f.y(), f.z(), t.x(), t.y(), t.z()};
        }
        return w;
    }

    /**
     * Evaluates a grasp.
     *
     * @param contacts the contacts (may be empty)
     * @param centreOfMass the object's centre of mass, world frame, cm
     * @param rho the characteristic length, cm (&gt; 0)
     * @return the qualities
     */
    public GraspQuality evaluate(List<GraspContact> contacts, Vec3 centreOfMass, double rho) {
        return evaluateWrenches(wrenches(contacts, centreOfMass, rho));
    }

    /**
     * Evaluates given per-contact wrench sets (for tests and references with their own cones).
     *
     * @param perContact per contact its wrenches, each a 6-vector
     * @return the qualities
     */
    public GraspQuality evaluateWrenches(List<double[][]> perContact) {
        double[][] all = perContact.stream().flatMap(Arrays::stream).toArray(double[][]::new);
        double scale = maxAbs(all);
        double tolerance = ConvexHullNd.RELATIVE_TOLERANCE * Math.max(scale, Double.MIN_NORMAL);
        WrenchSpaceEpsilon.Result e;
        synchronized (workspace) {
            e = workspace.epsilon(all, DIM, tolerance);
        }
        double rankTolerance = 1e-9 * Math.max(1, scale);
        // a ball of radius ε > the rank tolerance inside the hull: every direction has a wrench
        // reaching ε along it, so the greedy rank picks 6 residuals above the tolerance
        int rank =
                e.originInside() && e.fullDimensional() && e.epsilon() > rankTolerance
                        ? DIM
                        : LinearAlgebra.rank(all, DIM, rankTolerance);
        boolean closure =
                e.fullDimensional()
                        && e.originInside()
                        && rank == DIM
                        && e.epsilon() > 10 * tolerance;
        double epsLinf = Double.NaN;
        String note = "";
        if (linf) {
            try {
                epsLinf = epsilonLinf(perContact);
            } catch (CapExceeded ex) {
                note = ex.getMessage();
            }
        } else {
            note = "L-infinity not requested";
        }
        double vol = Double.NaN;
        int facets = 0;
        if (volume) {
            ConvexHullNd hull = ConvexHullNd.of(all, DIM);
            vol = hull.volume();
            facets = hull.facetCount();
        }
        return new GraspQuality(
                perContact.size(),
                edges,
                all.length,
                rank,
                closure,
                e.epsilon(),
                epsLinf,
                note,
                vol,
                Wrench.of(e.weakest()),
                facets);
    }

    /**
     * The epsilon of a wrench set: the signed distance of the origin to the boundary of its hull
     * ({@link WrenchSpaceEpsilon}), 0 when it is flat around the origin.
     *
     * @param points 6-vectors
     * @return epsilon
     */
    public static double epsilonOf(double[][] points) {
        double tolerance =
                ConvexHullNd.RELATIVE_TOLERANCE * Math.max(maxAbs(points), Double.MIN_NORMAL);
        return WrenchSpaceEpsilon.of(points, DIM, tolerance).epsilon();
    }

    private double epsilonLinf(List<double[][]> perContact) {
        List<double[]> sum = new ArrayList<>();
        sum.add(new double[DIM]);
        long full = 1;
        for (double[][] w : perContact) {
            full = Math.min(Long.MAX_VALUE / 1000, full * (w.length + 1));
        }
        for (int i = 0; i < perContact.size(); i++) {
            double[][] w = perContact.get(i);
            long size = (long) sum.size() * (w.length + 1);
            if (size > linfCap) {
                throw new CapExceeded(
                        "the Minkowski sum of "
                                + perContact.size()
                                + " contacts' {0, edge wrenches} sets has "
                                + full
                                + " points; after "
                                + i
                                + " contacts its hull vertices times the next "
                                + (w.length + 1)
                                + " choices are "
                                + size
                                + " points, over the cap of "
                                + linfCap
                                + " (use fewer --edges, fewer contacts, or L1)");
            }
            List<double[]> next = new ArrayList<>((int) size);
            for (double[] s : sum) {
                next.add(s);
                for (double[] e : w) {
                    double[] p = new double[DIM];
                    for (int c = 0; c < DIM; c++) {
                        p[c] = s[c] + e[c];
                    }
                    next.add(p);
                }
            }
            sum = next;
            if (sum.size() > REDUCE_ABOVE && i < perContact.size() - 1) {
                double[][] pts = sum.toArray(double[][]::new);
                ConvexHullNd h = ConvexHullNd.of(pts, DIM);
                if (h.isFullDimensional()) {
                    List<double[]> kept = new ArrayList<>();
                    for (int v : h.vertices()) {
                        kept.add(pts[v]);
                    }
                    sum = kept;
                }
            }
        }
        return epsilonOf(sum.toArray(double[][]::new));
    }

    private static double maxAbs(double[][] pts) {
        double m = 0;
        for (double[] p : pts) {
            for (double c : p) {
                m = Math.max(m, Math.abs(c));
            }
        }
        return m;
    }

    /** The L∞ Minkowski sum is over the cap. */
    private static final class CapExceeded extends RuntimeException {
        private static final long serialVersionUID = 1L;

        CapExceeded(String message) {
            super(message);
        }
    }
}
