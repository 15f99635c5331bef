package org.graspsim.grasp;

import java.util.ArrayList;
import java.util.List;

/**
 * The epsilon of a wrench set W without its full hull: {@code ε = min over unit u of max_i u·w_i}
 * (the support function's minimum on the unit sphere), which is the signed distance of the origin
 * to the boundary of conv W:
 *
 * <ul>
 *   <li>origin inside: the radius of the largest origin-centred ball inside, i.e. the hull's
 *       smallest facet offset (Ferrari &amp; Canny 1992), by {@link ExpandingPolytope} from a
 *       simplex around the origin;
 *   <li>origin outside: minus its distance to conv W, by {@link MinNormPoint} (Wolfe); the weakest
 *       direction then points from the nearest point away from the set;
 *   <li>origin on the boundary, or in a wrench space of fewer than d dimensions: 0.
 * </ul>
 *
 * When either algorithm gives up on rounding (a degenerate corral or facet, never seen in the
 * tests) the answer comes from the full {@link ConvexHullNd} instead (its smallest facet offset, or
 * 0 when it is flat): the same number when the origin is inside.
 */
final class WrenchSpaceEpsilon {
    /** give up the expansion after this many facets (the full hull of 160 wrenches: ~16 000) */
    private static final int MAX_FACETS = 200_000;

    /**
     * The result.
     *
     * @param epsilon the signed distance
     * @param weakest the unit direction u attaining the minimum
     * @param fullDimensional whether the set spans d dimensions around the origin (false for a flat
     *     set; true also when the origin is outside)
     * @param originInside whether the origin lies in conv W (within the tolerance)
     * @param facetsBuilt facets the expansion built (the full hull's count on the fallback)
     * @param fallback whether the full hull was used
     */
    record Result(
            double epsilon,
            double[] weakest,
            boolean fullDimensional,
            boolean originInside,
            int facetsBuilt,
            boolean fallback) {}

    /** the expanding polytope's workspace, reused by every evaluation of this instance */
    private final ExpandingPolytope polytope = new ExpandingPolytope();

    /** A workspace; one instance serves one thread at a time. */
    WrenchSpaceEpsilon() {}

    /**
     * The epsilon of a set, in a fresh workspace.
     *
     * @param points the wrenches, each of length dim (not modified)
     * @param dim the dimension
     * @param tolerance the plane tolerance, in the points' units
     * @return the epsilon and its direction
     */
    static Result of(double[][] points, int dim, double tolerance) {
        return new WrenchSpaceEpsilon().epsilon(points, dim, tolerance);
    }

    /**
     * The epsilon of a set, reusing this workspace.
     *
     * @param points the wrenches, each of length dim (not modified)
     * @param dim the dimension
     * @param tolerance the plane tolerance, in the points' units
     * @return the epsilon and its direction
     */
    Result epsilon(double[][] points, int dim, double tolerance) {
        if (points.length == 0) {
            double[] u = new double[dim];
            u[0] = 1;
            return new Result(0, u, false, false, 0, false);
        }
        MinNormPoint near = MinNormPoint.of(points, dim, tolerance);
        if (!near.converged) {
            return fromHull(points, dim);
        }
        double dist = LinearAlgebra.norm(near.point);
        if (dist > tolerance) {
            double[] u = near.point.clone();
            for (int c = 0; c < dim; c++) {
                u[c] = -u[c] / dist;
            }
            return new Result(-dist, u, true, false, 0, false);
        }
        List<double[]> basis = new ArrayList<>();
        int[] simplex = extend(points, dim, near.corral, basis, tolerance);
        if (simplex == null) {
            return new Result(0, orthogonal(dim, basis), false, true, 0, false);
        }
        ExpandingPolytope.Result r = polytope.run(points, dim, simplex, tolerance, MAX_FACETS);
        if (r == null) {
            return fromHull(points, dim);
        }
        return new Result(r.offset(), r.normal(), true, true, r.facetsBuilt(), false);
    }

    private static Result fromHull(double[][] points, int dim) {
        ConvexHullNd hull = ConvexHullNd.of(points, dim);
        if (!hull.isFullDimensional()) {
            return new Result(0, hull.offAxis(), false, true, 0, true);
        }
        int best = 0;
        for (int k = 1; k < hull.facetCount(); k++) {
            if (hull.offset(k) < hull.offset(best)) {
                best = k;
            }
        }
        double eps = hull.offset(best);
        return new Result(
                eps, hull.normal(best), true, eps >= -hull.tolerance(), hull.facetCount(), true);
    }

    /**
     * Extends the corral (affinely independent, its simplex holding the origin) to d+1 affinely
     * independent points, each added the furthest from the affine hull of those before.
     *
     * @return the simplex, or null when the set's affine hull has fewer than d dimensions (the
     *     basis then spans it, relative to the corral's first point)
     */
    private static int[] extend(
            double[][] points, int dim, int[] corral, List<double[]> basis, double tolerance) {
        int[] simplex = new int[dim + 1];
        double[] origin = points[corral[0]];
        simplex[0] = corral[0];
        int k = 1;
        for (int i = 1; i < corral.length; i++) {
            double[] r = LinearAlgebra.residual(points[corral[i]], origin, basis);
            double n = LinearAlgebra.norm(r);
            if (n > 100 * tolerance) {
                scale(r, 1 / n);
                basis.add(r);
                simplex[k++] = corral[i];
            }
        }
        while (k <= dim) {
            int best = -1;
            double bestDistance = 100 * tolerance;
            double[] bestResidual = null;
            for (int p = 0; p < points.length; p++) {
                double[] r = LinearAlgebra.residual(points[p], origin, basis);
                double d = LinearAlgebra.norm(r);
                if (d > bestDistance) {
                    bestDistance = d;
                    best = p;
                    bestResidual = r;
                }
            }
            if (best < 0) {
                return null;
            }
            scale(bestResidual, 1 / bestDistance);
            basis.add(bestResidual);
            simplex[k++] = best;
        }
        return simplex;
    }

    private static void scale(double[] v, double f) {
        for (int c = 0; c < v.length; c++) {
            v[c] *= f;
        }
    }

    /** A unit vector orthogonal to the basis (the coordinate axis with the largest residual). */
    private static double[] orthogonal(int dim, List<double[]> basis) {
        double[] best = LinearAlgebra.mostOrthogonalAxis(dim, basis);
        scale(best, 1 / LinearAlgebra.norm(best));
        return best;
    }
}
