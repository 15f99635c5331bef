package org.graspsim.grasp;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.graspsim.core.math.Vec3;

/**
 * Builds the grasp wrench space of a set of contacts and evaluates its qualities.
 *
 * <p>Contact i at p_i with inward normal n_i and friction μ_i contributes the edge wrenches
 * {@code w_ij = (f_ij, (p_i − c) × f_ij / ρ)} of its linearised friction cone
 * ({@link FrictionCone}), with c the object's centre of mass and ρ its characteristic length
 * (GraspIt's maximum radius from the centre of mass), which makes the qualities independent of
 * scale. The L1 space is the convex hull of all edge wrenches, the L∞ space the hull of the
 * Minkowski sum of the sets {0, w_i1..w_im} (Ferrari &amp; Canny 1992).
 *
 * <p>The L∞ sum has (m+1)^n points; it is built contact by contact, keeping only the hull
 * vertices of each partial sum once it spans 6 dimensions, and it is refused (epsilon NaN with a
 * note) when a partial sum before that reduction would exceed {@code linfCap} points. The cap
 * exists because Minkowski sums have many facets: 6 contacts with 4 edges reach 2 030 points
 * whose hull has about 10⁵ simplicial facets (seconds); the default {@value #DEFAULT_LINF_CAP}
 * admits 4 contacts with 8 edges. L1 has no cap (20 contacts × 8 edges: about 16 000 facets).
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

    /**
     * An analysis.
     *
     * @param edges friction cone edges per contact, {@value FrictionCone#MIN_EDGES}..{@value
     *     FrictionCone#MAX_EDGES}
     * @param linf whether to compute the L∞ epsilon too
     * @param linfCap the largest L∞ partial Minkowski sum, points (&ge; 1)
     */
    public GraspAnalysis(int edges, boolean linf, int linfCap) {
        FrictionCone.checkEdges(edges);
        if (linfCap < 1) {
            throw new IllegalArgumentException("L-infinity cap must be >= 1, got " + linfCap);
        }
        this.edges = edges;
        this.linf = linf;
        this.linfCap = linfCap;
    }

    /**
     * The default analysis: 8 edges, L∞ with the default cap.
     *
     * @return the analysis
     */
    public static GraspAnalysis standard() {
        return new GraspAnalysis(FrictionCone.DEFAULT_EDGES, true, DEFAULT_LINF_CAP);
    }

    /** @return the friction cone edges per contact */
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
        ConvexHullNd hull = ConvexHullNd.of(all, DIM);
        int rank = LinearAlgebra.rank(all, DIM, 1e-9 * Math.max(1, maxAbs(all)));
        double eps;
        double[] weakest;
        if (hull.isFullDimensional()) {
            int k = minOffsetFacet(hull);
            eps = hull.offset(k);
            weakest = hull.normal(k);
        } else {
            eps = 0;
            weakest = hull.offAxis();
        }
        boolean closure = hull.isFullDimensional() && rank == DIM && eps > 10 * hull.tolerance();
        double epsLinf = Double.NaN;
        String note = "";
        if (linf) {
            try {
                epsLinf = epsilonLinf(perContact);
            } catch (CapExceeded e) {
                note = e.getMessage();
            }
        } else {
            note = "L-infinity not requested";
        }
        return new GraspQuality(perContact.size(), edges, all.length, rank, closure, eps, epsLinf,
                note, hull.volume(), Wrench.of(weakest), hull.facetCount());
    }

    /**
     * The epsilon of a wrench set's hull: its smallest facet offset, 0 when it is flat.
     *
     * @param points 6-vectors
     * @return epsilon
     */
    public static double epsilonOf(double[][] points) {
        ConvexHullNd hull = ConvexHullNd.of(points, DIM);
        return hull.isFullDimensional() ? hull.offset(minOffsetFacet(hull)) : 0;
    }

    private static int minOffsetFacet(ConvexHullNd hull) {
        int best = 0;
        for (int k = 1; k < hull.facetCount(); k++) {
            if (hull.offset(k) < hull.offset(best)) {
                best = k;
            }
        }
        return best;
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
                throw new CapExceeded("the Minkowski sum of "
                        + perContact.size() + " contacts' {0, edge wrenches} sets has " + full
                        + " points; after " + i + " contacts its hull vertices times the next "
                        + (w.length + 1) + " choices are " + size + " points, over the cap of "
                        + linfCap + " (use fewer --edges, fewer contacts, or L1)");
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
