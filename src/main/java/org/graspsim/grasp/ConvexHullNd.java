package org.graspsim.grasp;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The convex hull of points in d dimensions (d &ge; 2), by Quickhull (Barber, Dobkin, Huhdanpaa
 * 1996) with simplicial facets; written for graspsim's 6-D grasp wrench spaces.
 *
 * <p>Each facet is a hyperplane {@code n·x = b} with a unit outward normal n; the hull is {@code
 * n·x ≤ b} for every facet. Degenerate input is handled:
 *
 * <ul>
 *   <li>duplicated points and points within the plane tolerance of a facet (coplanar points) are
 *       treated as inside: they never become vertices, the facets' planes are unchanged;
 *   <li>input whose affine hull has fewer than d dimensions (fewer than d+1 points, all points on
 *       one hyperplane) has no d-dimensional hull: {@link #isFullDimensional()} is false, the
 *       volume is 0, there are no facets, and {@link #affineDimension()} and {@link #offAxis()}
 *       describe the flat.
 * </ul>
 *
 * The plane tolerance is {@value #RELATIVE_TOLERANCE} times the largest coordinate magnitude.
 */
public final class ConvexHullNd {
    /** plane tolerance relative to the largest absolute coordinate */
    public static final double RELATIVE_TOLERANCE = 1e-10;

    private final int dim;
    private final double[][] points;
    private final double tolerance;
    private final List<Facet> facets = new ArrayList<>();
    private int affineDimension;
    private double[] offAxis;
    private double[] interior;

    /** A simplicial facet. */
    private static final class Facet {
        final int[] vertices;
        final double[] normal;
        double offset;
        final Facet[] neighbours;
        int[] outside = new int[4];
        int outsideCount;
        int furthest = -1;
        double furthestDistance;
        boolean dead;
        boolean visible;

        Facet(int[] vertices, int dim) {
            this.vertices = vertices;
            this.normal = new double[dim];
            this.neighbours = new Facet[dim];
        }

        void addOutside(int p, double d) {
            if (outsideCount == outside.length) {
                outside = Arrays.copyOf(outside, outside.length * 2);
            }
            outside[outsideCount++] = p;
            if (furthest < 0 || d > furthestDistance) {
                furthest = p;
                furthestDistance = d;
            }
        }
    }

    private ConvexHullNd(double[][] points, int dim) {
        this.points = points;
        this.dim = dim;
        double scale = 0;
        for (double[] p : points) {
            for (double c : p) {
                scale = Math.max(scale, Math.abs(c));
            }
        }
        this.tolerance = RELATIVE_TOLERANCE * Math.max(scale, Double.MIN_NORMAL);
    }

    /**
     * Builds the hull.
     *
     * @param points the points, each of length {@code dim}; not modified, not copied
     * @param dim the dimension, &ge; 2
     * @return the hull
     * @throws IllegalArgumentException for a point of another length or a non-finite coordinate
     */
    public static ConvexHullNd of(double[][] points, int dim) {
        if (dim < 2) {
            throw new IllegalArgumentException("hull dimension must be >= 2, got " + dim);
        }
        for (int i = 0; i < points.length; i++) {
            if (points[i].length != dim) {
                throw new IllegalArgumentException(
                        "point "
                                + i
                                + " has "
                                + points[i].length
                                + " coordinates, expected "
                                + dim);
            }
            for (double c : points[i]) {
                if (!Double.isFinite(c)) {
                    throw new IllegalArgumentException(
                            "point " + i + " is not finite: " + Arrays.toString(points[i]));
                }
            }
        }
        ConvexHullNd h = new ConvexHullNd(points, dim);
        h.build();
        return h;
    }

    /**
     * @return the dimension d
     */
    public int dimension() {
        return dim;
    }

    /**
     * @return whether the points span d dimensions (then the hull has facets and a volume)
     */
    public boolean isFullDimensional() {
        return affineDimension == dim;
    }

    /**
     * @return the dimension of the points' affine hull, 0..d (-1 for no points)
     */
    public int affineDimension() {
        return affineDimension;
    }

    /**
     * For a flat point set: a unit vector orthogonal to its affine hull, oriented so that the flat
     * lies at a non-positive offset ({@code u·x ≤ 0} for the points: the origin is on the flat or
     * on the side u points to).
     *
     * @return the vector (a copy), or null for full-dimensional input
     */
    public double[] offAxis() {
        return offAxis == null ? null : offAxis.clone();
    }

    /**
     * @return the plane tolerance used, in the points' units
     */
    public double tolerance() {
        return tolerance;
    }

    /**
     * @return the number of (simplicial) facets
     */
    public int facetCount() {
        return facets.size();
    }

    /**
     * A facet's unit outward normal.
     *
     * @param k 0..facetCount-1
     * @return a copy
     */
    public double[] normal(int k) {
        return facets.get(k).normal.clone();
    }

    /**
     * A facet's offset b in {@code n·x = b} (the origin's distance to the plane, positive when the
     * origin is on the inner side).
     *
     * @param k 0..facetCount-1
     * @return b
     */
    public double offset(int k) {
        return facets.get(k).offset;
    }

    /**
     * A facet's vertices (indices into the input).
     *
     * @param k 0..facetCount-1
     * @return a copy
     */
    public int[] facetVertices(int k) {
        return facets.get(k).vertices.clone();
    }

    /**
     * @return the indices of the hull's vertices, ascending
     */
    public int[] vertices() {
        return facets.stream()
                .flatMapToInt(f -> Arrays.stream(f.vertices))
                .distinct()
                .sorted()
                .toArray();
    }

    /**
     * The d-dimensional volume: the facets' simplices coned to an interior point.
     *
     * @return the volume, 0 for flat input
     */
    public double volume() {
        if (!isFullDimensional()) {
            return 0;
        }
        double sum = 0;
        double[][] m = new double[dim][dim];
        for (Facet f : facets) {
            for (int r = 0; r < dim; r++) {
                double[] v = points[f.vertices[r]];
                for (int c = 0; c < dim; c++) {
                    m[r][c] = v[c] - interior[c];
                }
            }
            sum += Math.abs(LinearAlgebra.determinant(m));
        }
        double factorial = 1;
        for (int i = 2; i <= dim; i++) {
            factorial *= i;
        }
        return sum / factorial;
    }

    private void build() {
        int[] simplex = initialSimplex();
        if (simplex == null) {
            return;
        }
        interior = new double[dim];
        for (int v : simplex) {
            for (int c = 0; c < dim; c++) {
                interior[c] += points[v][c] / (dim + 1);
            }
        }
        List<Facet> initial = new ArrayList<>();
        for (int skip = 0; skip <= dim; skip++) {
            int[] verts = new int[dim];
            for (int i = 0, k = 0; i <= dim; i++) {
                if (i != skip) {
                    verts[k++] = simplex[i];
                }
            }
            Facet f = new Facet(verts, dim);
            plane(f);
            initial.add(f);
        }
        // facet "skip" and facet j share all vertices but simplex[skip] and simplex[j]
        for (int s = 0; s <= dim; s++) {
            Facet f = initial.get(s);
            for (int i = 0; i < dim; i++) {
                int v = f.vertices[i];
                int j = indexOf(simplex, v);
                f.neighbours[i] = initial.get(j);
            }
        }
        boolean[] used = new boolean[points.length];
        for (int v : simplex) {
            used[v] = true;
        }
        ArrayDeque<Facet> pending = new ArrayDeque<>();
        int[] all = new int[points.length];
        int n = 0;
        for (int p = 0; p < points.length; p++) {
            if (!used[p]) {
                all[n++] = p;
            }
        }
        assign(all, n, initial);
        for (Facet f : initial) {
            facets.add(f);
            if (f.outsideCount > 0) {
                pending.add(f);
            }
        }
        while (!pending.isEmpty()) {
            Facet f = pending.poll();
            if (f.dead || f.outsideCount == 0) {
                continue;
            }
            List<Facet> created = addPoint(f.furthest, f);
            for (Facet c : created) {
                if (c.outsideCount > 0) {
                    pending.add(c);
                }
            }
        }
        facets.removeIf(x -> x.dead);
    }

    private static int indexOf(int[] a, int v) {
        for (int i = 0; i < a.length; i++) {
            if (a[i] == v) {
                return i;
            }
        }
        throw new IllegalStateException("vertex " + v + " not in " + Arrays.toString(a));
    }

    /** Adds point p, which lies outside facet start; returns the new facets. */
    private List<Facet> addPoint(int p, Facet start) {
        double[] x = points[p];
        List<Facet> visible = new ArrayList<>();
        ArrayDeque<Facet> queue = new ArrayDeque<>();
        start.visible = true;
        queue.add(start);
        while (!queue.isEmpty()) {
            Facet f = queue.poll();
            visible.add(f);
            for (Facet g : f.neighbours) {
                if (!g.visible && distance(g, x) > tolerance) {
                    g.visible = true;
                    queue.add(g);
                }
            }
        }
        List<Facet> created = new ArrayList<>();
        Map<RidgeKey, Facet> open = new HashMap<>();
        for (Facet f : visible) {
            for (int i = 0; i < dim; i++) {
                Facet g = f.neighbours[i];
                if (g.visible) {
                    continue;
                }
                int[] verts = f.vertices.clone();
                verts[i] = p;
                Facet c = new Facet(verts, dim);
                plane(c);
                c.neighbours[i] = g;
                g.neighbours[indexOfNeighbour(g, f)] = c;
                // the other ridges of c contain p; link them pairwise among the new facets
                for (int j = 0; j < dim; j++) {
                    if (j == i) {
                        continue;
                    }
                    RidgeKey key = RidgeKey.without(verts, j);
                    Facet other = open.remove(key);
                    if (other == null) {
                        open.put(key, c);
                    } else {
                        c.neighbours[j] = other;
                        other.neighbours[indexOfOpposite(other, key)] = c;
                    }
                }
                created.add(c);
            }
        }
        if (!open.isEmpty()) {
            throw new IllegalStateException(
                    "convex hull: horizon not closed ("
                            + open.size()
                            + " open ridges) adding point "
                            + p);
        }
        int total = 0;
        for (Facet f : visible) {
            total += f.outsideCount;
        }
        int[] orphans = new int[total];
        int n = 0;
        for (Facet f : visible) {
            f.dead = true;
            for (int k = 0; k < f.outsideCount; k++) {
                if (f.outside[k] != p) {
                    orphans[n++] = f.outside[k];
                }
            }
            f.outside = null;
            f.outsideCount = 0;
        }
        assign(orphans, n, created);
        facets.addAll(created);
        return created;
    }

    private static int indexOfNeighbour(Facet g, Facet f) {
        for (int k = 0; k < g.neighbours.length; k++) {
            if (g.neighbours[k] == f) {
                return k;
            }
        }
        throw new IllegalStateException("convex hull: neighbour links broken");
    }

    /** The index of the vertex of f not in the ridge key. */
    private static int indexOfOpposite(Facet f, RidgeKey key) {
        for (int k = 0; k < f.vertices.length; k++) {
            if (Arrays.binarySearch(key.sorted, f.vertices[k]) < 0) {
                return k;
            }
        }
        throw new IllegalStateException("convex hull: ridge not in facet");
    }

    private void assign(int[] candidates, int n, List<Facet> targets) {
        for (int k = 0; k < n; k++) {
            int p = candidates[k];
            double[] x = points[p];
            for (Facet f : targets) {
                double d = distance(f, x);
                if (d > tolerance) {
                    f.addOutside(p, d);
                    break;
                }
            }
        }
    }

    private double distance(Facet f, double[] x) {
        double s = -f.offset;
        for (int c = 0; c < dim; c++) {
            s += f.normal[c] * x[c];
        }
        return s;
    }

    /** Sets the facet's unit normal and offset, oriented away from the interior point. */
    private void plane(Facet f) {
        double[][] rows = new double[dim - 1][dim];
        double[] v0 = points[f.vertices[0]];
        for (int r = 1; r < dim; r++) {
            double[] v = points[f.vertices[r]];
            for (int c = 0; c < dim; c++) {
                rows[r - 1][c] = v[c] - v0[c];
            }
        }
        double[] n = LinearAlgebra.nullVector(rows, dim);
        double b = 0;
        for (int c = 0; c < dim; c++) {
            b += n[c] * v0[c];
        }
        double side = -b;
        for (int c = 0; c < dim; c++) {
            side += n[c] * interior[c];
        }
        if (side > 0) {
            for (int c = 0; c < dim; c++) {
                n[c] = -n[c];
            }
            b = -b;
        }
        System.arraycopy(n, 0, f.normal, 0, dim);
        f.offset = b;
    }

    /**
     * Chooses d+1 affinely independent points greedily (each the farthest from the affine hull of
     * those before); sets the affine dimension and, for flat input, the off-axis.
     */
    private int[] initialSimplex() {
        if (points.length == 0) {
            affineDimension = -1;
            offAxis = new double[dim];
            offAxis[0] = 1;
            return null;
        }
        int first = 0;
        for (int p = 1; p < points.length; p++) {
            if (points[p][0] < points[first][0]) {
                first = p;
            }
        }
        int[] chosen = new int[dim + 1];
        chosen[0] = first;
        double[] origin = points[first];
        List<double[]> basis = new ArrayList<>();
        for (int k = 1; k <= dim; k++) {
            int best = -1;
            double bestDistance = 0;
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
            if (best < 0 || bestDistance <= tolerance * 100) {
                affineDimension = k - 1;
                offAxis = complement(basis, origin);
                return null;
            }
            chosen[k] = best;
            for (int c = 0; c < dim; c++) {
                bestResidual[c] /= bestDistance;
            }
            basis.add(bestResidual);
        }
        affineDimension = dim;
        return chosen;
    }

    /** A unit vector orthogonal to the basis, with the flat through origin at offset &le; 0. */
    private double[] complement(List<double[]> basis, double[] origin) {
        double[] best = LinearAlgebra.mostOrthogonalAxis(dim, basis);
        double bestNorm = LinearAlgebra.norm(best);
        // the component of the origin point orthogonal to the flat, if any, fixes the sign
        double[] toFlat = LinearAlgebra.residual(origin, new double[dim], basis);
        double along = LinearAlgebra.norm(toFlat);
        if (along > tolerance * 100) {
            best = toFlat;
            bestNorm = along;
        }
        for (int c = 0; c < dim; c++) {
            best[c] /= bestNorm;
        }
        if (LinearAlgebra.dot(best, origin) > 0) {
            for (int c = 0; c < dim; c++) {
                best[c] = -best[c];
            }
        }
        return best;
    }

    /** A ridge (d-1 vertices) as a sorted index set. */
    private static final class RidgeKey {
        final int[] sorted;
        final int hash;

        RidgeKey(int[] sorted) {
            this.sorted = sorted;
            this.hash = Arrays.hashCode(sorted);
        }

        static RidgeKey without(int[] verts, int skip) {
            int[] s = new int[verts.length - 1];
            for (int i = 0, k = 0; i < verts.length; i++) {
                if (i != skip) {
                    s[k++] = verts[i];
                }
            }
            Arrays.sort(s);
            return new RidgeKey(s);
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof RidgeKey r && Arrays.equals(sorted, r.sorted);
        }

        @Override
        public int hashCode() {
            return hash;
        }
    }
}
