package org.graspsim.grasp;

import java.util.Arrays;

/**
 * The distance from the origin, inside a point set's convex hull, to the hull's boundary: the
 * smallest facet offset, found by an expanding polytope (as EPA, van den Bergen 2001, in d
 * dimensions) that builds only the facets near the origin instead of the whole hull.
 *
 * <p>The polytope P starts as a simplex of input points holding the origin and stays inside the
 * hull, so its smallest facet offset b is a lower bound of the hull's. The facet F with the
 * smallest offset is taken; the input point p furthest along its normal n is found. If {@code n·p ≤
 * b + tolerance}, the plane of F supports the whole set, so the hull's smallest offset is at most
 * b: b is the answer and n the weakest direction. Otherwise p is added to P as in Quickhull (the
 * facets visible from p, found by a search from F over neighbours, are replaced by the cone from p
 * to their horizon) and the loop repeats.
 *
 * <p>An instance is a workspace: its facets live in primitive arrays (vertices, normals, offsets,
 * neighbours and flags indexed by facet number) and its priority queue is a binary heap of facet
 * numbers, all kept between runs, so that a sensor evaluating every step allocates almost nothing.
 * One instance serves one thread at a time.
 */
final class ExpandingPolytope {
    /** the answer: the smallest facet offset, its unit outward normal and the facets built */
    record Result(double offset, double[] normal, int facetsBuilt) {}

    private static final byte DEAD = 1;
    private static final byte VISIBLE = 2;
    private static final byte EXACT = 4;

    private final RidgeTable ridges = new RidgeTable();

    // the current run's input
    private double[] pts = new double[0];
    private int n;
    private int dim;
    private double tolerance;
    private double[] interior = new double[0];
    private double[][] rows = new double[0][];

    // the polytope's vertices by label (the order they joined it): their point indices
    private int[] vertexPoint = new int[16];
    private int labels;

    // facets, by number: vertex labels, ascending, and neighbours (dim each; neighbour i is across
    // from vertex i), unit outward normal (dim), offset, flags
    private int[] fVert = new int[0];
    private int[] fNbr = new int[0];
    private double[] fNorm = new double[0];
    private double[] fOff = new double[0];
    private byte[] fFlag = new byte[0];
    private double[] fDist = new double[0]; // distance of point fDistPoint - 1 from the facet
    private int[] fDistPoint = new int[0];
    private int facets;
    private int built;

    // the heap of facet numbers by offset, the visible facets of a new point, the new facets
    private int[] heap = new int[64];
    private int heapSize;
    private int[] vis = new int[64];
    private int[] created = new int[64];
    private int createdCount;

    /**
     * Runs the expansion in a fresh workspace.
     *
     * @param points the points, each of length dim
     * @param dim the dimension
     * @param simplex dim+1 affinely independent point indices whose simplex holds the origin
     * @param tolerance the plane tolerance, in the points' units
     * @param maxFacets give up after building this many facets
     * @return the smallest facet offset of the hull and its normal, or null when the expansion gave
     *     up (the facet cap, or a degenerate new facet)
     */
    static Result of(double[][] points, int dim, int[] simplex, double tolerance, int maxFacets) {
        return new ExpandingPolytope().run(points, dim, simplex, tolerance, maxFacets);
    }

    /**
     * Runs the expansion, reusing this workspace's arrays.
     *
     * @param points the points, each of length dim
     * @param dim the dimension
     * @param simplex dim+1 affinely independent point indices whose simplex holds the origin
     * @param tolerance the plane tolerance, in the points' units
     * @param maxFacets give up after building this many facets
     * @return as {@link #of}
     */
    Result run(double[][] points, int dim, int[] simplex, double tolerance, int maxFacets) {
        if (dim > 6 || dim < 3 || points.length > 0xFFFF) {
            return null; // the ridge keys hold at most four 16-bit labels
        }
        load(points, dim, tolerance, simplex);
        for (int skip = 0; skip <= dim; skip++) {
            int f = newFacet();
            for (int i = 0, k = 0; i <= dim; i++) {
                if (i != skip) {
                    fVert[f * dim + k++] = i; // the simplex's vertex i has label i
                }
            }
            if (!plane(f)) {
                return null;
            }
            fFlag[f] = EXACT;
        }
        for (int f = 0; f <= dim; f++) {
            for (int i = 0; i < dim; i++) {
                fNbr[f * dim + i] = fVert[f * dim + i]; // the facet skipping that vertex
            }
            push(f);
        }
        while (heapSize > 0) {
            int f = pop();
            if ((fFlag[f] & DEAD) != 0) {
                continue;
            }
            int best = -1;
            double reach = Double.NEGATIVE_INFINITY;
            int nf = f * dim;
            for (int i = 0, o = 0; i < n; i++, o += dim) {
                double d = 0;
                for (int c = 0; c < dim; c++) {
                    d += fNorm[nf + c] * pts[o + c];
                }
                if (d > reach) {
                    reach = d;
                    best = i;
                }
            }
            if (reach - fOff[f] <= tolerance) {
                if ((fFlag[f] & EXACT) != 0) {
                    return new Result(fOff[f], Arrays.copyOfRange(fNorm, nf, nf + dim), built);
                }
                // the pencil-derived plane: recompute it from the vertices and look again
                if (!plane(f)) {
                    return null;
                }
                fFlag[f] |= EXACT;
                push(f);
                continue;
            }
            if (!addPoint(best, f) || built > maxFacets) {
                return null;
            }
            for (int k = 0; k < createdCount; k++) {
                push(created[k]);
            }
        }
        return null;
    }

    private void load(double[][] points, int dim, double tolerance, int[] simplex) {
        this.n = points.length;
        this.dim = dim;
        this.tolerance = tolerance;
        if (pts.length < n * dim) {
            pts = new double[n * dim];
        }
        for (int i = 0; i < n; i++) {
            System.arraycopy(points[i], 0, pts, i * dim, dim);
        }
        if (interior.length != dim) {
            interior = new double[dim];
            rows = new double[dim - 1][dim];
        }
        Arrays.fill(interior, 0);
        for (int v : simplex) {
            for (int c = 0; c < dim; c++) {
                interior[c] += points[v][c] / (dim + 1);
            }
        }
        vertexPoint = ensure(vertexPoint, n);
        System.arraycopy(simplex, 0, vertexPoint, 0, dim + 1);
        labels = dim + 1;
        facets = 0;
        built = 0;
        heapSize = 0;
    }

    /** A new facet's number (its flags cleared); the arrays grow as needed. */
    private int newFacet() {
        if (facets == fOff.length) {
            int cap = Math.max(256, facets * 2);
            fVert = Arrays.copyOf(fVert, cap * dim);
            fNbr = Arrays.copyOf(fNbr, cap * dim);
            fNorm = Arrays.copyOf(fNorm, cap * dim);
            fOff = Arrays.copyOf(fOff, cap);
            fFlag = Arrays.copyOf(fFlag, cap);
            fDist = Arrays.copyOf(fDist, cap);
            fDistPoint = Arrays.copyOf(fDistPoint, cap);
        } else if (fVert.length < fOff.length * dim) {
            // the dimension grew since the arrays were sized
            fVert = Arrays.copyOf(fVert, fOff.length * dim);
            fNbr = Arrays.copyOf(fNbr, fOff.length * dim);
            fNorm = Arrays.copyOf(fNorm, fOff.length * dim);
        }
        fFlag[facets] = 0;
        fDistPoint[facets] = 0;
        return facets++;
    }

    /**
     * The signed distance of point p from facet f's plane, remembered for the point being added
     * (the search tests a hidden facet once per visible neighbour, the cone needs it again).
     */
    private double distance(int f, int p) {
        if (fDistPoint[f] == p + 1) {
            return fDist[f];
        }
        double d = distanceNow(f, p);
        fDistPoint[f] = p + 1;
        fDist[f] = d;
        return d;
    }

    private double distanceNow(int f, int p) {
        double d = 0;
        int nf = f * dim;
        int o = p * dim;
        for (int c = 0; c < dim; c++) {
            d += fNorm[nf + c] * pts[o + c];
        }
        return d - fOff[f];
    }

    /**
     * Adds point p, outside facet start; the new facets are then {@code created[0..createdCount)};
     * false if one is degenerate.
     *
     * <p>A new facet spans a horizon ridge (shared by a visible facet f and a hidden one g) and p.
     * The hyperplanes through a ridge form a pencil spanned by those of f and g, so the new plane
     * is {@code d_f(p)·(n_g, b_g) − d_g(p)·(n_f, b_f)} with d the signed distances of p: it holds
     * p, and both weights are positive (d_f &gt; tolerance &ge; d_g), so it faces out. The plane of
     * the facet that ends the search is recomputed from its vertices.
     */
    private boolean addPoint(int p, int start) {
        int visCount = 0;
        fFlag[start] |= VISIBLE;
        vis = ensure(vis, 1);
        vis[visCount++] = start;
        for (int h = 0; h < visCount; h++) {
            int f = vis[h];
            for (int i = 0; i < dim; i++) {
                int g = fNbr[f * dim + i];
                if ((fFlag[g] & VISIBLE) == 0 && distance(g, p) > tolerance) {
                    fFlag[g] |= VISIBLE;
                    vis = ensure(vis, visCount + 1);
                    vis[visCount++] = g;
                }
            }
        }
        int horizon = 0;
        for (int h = 0; h < visCount; h++) {
            int f = vis[h];
            for (int i = 0; i < dim; i++) {
                horizon += (fFlag[fNbr[f * dim + i]] & VISIBLE) != 0 ? 0 : 1;
            }
        }
        created = ensure(created, horizon);
        createdCount = 0;
        int label = labels++; // above every label so far: the new facets stay sorted
        vertexPoint[label] = p;
        ridges.startGeneration(horizon * (dim - 1));
        for (int h = 0; h < visCount; h++) {
            int f = vis[h];
            double df = distance(f, p);
            for (int i = 0; i < dim; i++) {
                int g = fNbr[f * dim + i];
                if ((fFlag[g] & VISIBLE) != 0) {
                    continue;
                }
                int c = newFacet(); // may grow the arrays: index them only after this
                int cv = c * dim;
                int fv = f * dim;
                int gv = g * dim;
                // f's vertices but i (still ascending), then the new one; g is across from it
                System.arraycopy(fVert, fv, fVert, cv, i);
                System.arraycopy(fVert, fv + i + 1, fVert, cv + i, dim - 1 - i);
                fVert[cv + dim - 1] = label;
                double dg = distance(g, p);
                double len = 0;
                for (int k = 0; k < dim; k++) {
                    double v = df * fNorm[gv + k] - dg * fNorm[fv + k];
                    fNorm[cv + k] = v;
                    len += v * v;
                }
                len = Math.sqrt(len);
                if (!(len > 1e-12 * df)) {
                    return false;
                }
                double inv = 1 / len;
                for (int k = 0; k < dim; k++) {
                    fNorm[cv + k] *= inv;
                }
                fOff[c] = (df * fOff[g] - dg * fOff[f]) * inv;
                built++;
                fNbr[cv + dim - 1] = g;
                fNbr[gv + indexOfNeighbour(g, f)] = c;
                created[createdCount++] = c;
                for (int j = 0; j < dim - 1; j++) {
                    long key = ridgeKey(fVert, cv, dim - 1, j);
                    int other = ridges.removeOrPut(key, c * 8 + j);
                    if (other >= 0) {
                        int o = other >> 3;
                        fNbr[cv + j] = o;
                        fNbr[o * dim + (other & 7)] = c;
                    }
                }
            }
        }
        if (ridges.size() != 0) {
            return false;
        }
        for (int h = 0; h < visCount; h++) {
            fFlag[vis[h]] |= DEAD;
        }
        return true;
    }

    private static int[] ensure(int[] a, int size) {
        return size <= a.length ? a : Arrays.copyOf(a, Math.max(size, 2 * a.length));
    }

    /**
     * The ridge of a new facet across from its vertex j (not the new one): the new vertex and the
     * facet's other old vertices, keyed by those (at most 4, ascending: v[from..from+old) but j)
     * labels, 16 bits each.
     */
    private static long ridgeKey(int[] v, int from, int old, int j) {
        long key = 0;
        for (int k = 0; k < old; k++) {
            if (k != j) {
                key = (key << 16) | v[from + k];
            }
        }
        return key;
    }

    private int indexOfNeighbour(int g, int f) {
        int gv = g * dim;
        for (int k = 0; k < dim; k++) {
            if (fNbr[gv + k] == f) {
                return k;
            }
        }
        throw new IllegalStateException("expanding polytope: neighbour links broken");
    }

    // the heap, ordered as java.util.PriorityQueue orders by offset

    private void push(int f) {
        heap = ensure(heap, heapSize + 1);
        int k = heapSize++;
        double key = fOff[f];
        while (k > 0) {
            int parent = (k - 1) >>> 1;
            int e = heap[parent];
            if (Double.compare(key, fOff[e]) >= 0) {
                break;
            }
            heap[k] = e;
            k = parent;
        }
        heap[k] = f;
    }

    private int pop() {
        int result = heap[0];
        int size = --heapSize;
        if (size > 0) {
            int x = heap[size];
            double key = fOff[x];
            int k = 0;
            int half = size >>> 1;
            while (k < half) {
                int child = 2 * k + 1;
                int cf = heap[child];
                int right = child + 1;
                if (right < size && Double.compare(fOff[cf], fOff[heap[right]]) > 0) {
                    child = right;
                    cf = heap[child];
                }
                if (Double.compare(key, fOff[cf]) <= 0) {
                    break;
                }
                heap[k] = cf;
                k = child;
            }
            heap[k] = x;
        }
        return result;
    }

    /** An open-addressing map from ridge keys to (new facet, vertex) codes, reused per point. */
    private static final class RidgeTable {
        private long[] keys = new long[1024];
        private int[] values = new int[1024];
        private int[] stamps = new int[1024];
        private int mask = 1023; // this generation's part of the arrays: a small one stays cached
        private int generation;
        private int size;

        /** Empties the table for about {@code expected} entries. */
        void startGeneration(int expected) {
            int cap = Integer.highestOneBit(Math.max(1, expected * 2 - 1)) << 1;
            cap = Math.max(cap, 64);
            if (cap > keys.length) {
                keys = new long[cap];
                values = new int[cap];
                stamps = new int[cap];
                generation = 0;
            }
            if (generation == Integer.MAX_VALUE) {
                // a long-running sensor: start the stamps again rather than overflow them
                Arrays.fill(stamps, 0);
                generation = 0;
            }
            mask = cap - 1;
            generation++;
            size = 0;
        }

        int size() {
            return size;
        }

        /** Removes and returns the value under key if present; else puts it and returns -1. */
        int removeOrPut(long key, int value) {
            int h = (int) (key ^ (key >>> 29) ^ (key >>> 47)) * 0x9E3779B9;
            int slot = (h ^ (h >>> 16)) & mask;
            int free = -1;
            while (stamps[slot] == generation || stamps[slot] == -generation) {
                if (stamps[slot] == generation && keys[slot] == key) {
                    stamps[slot] = -generation; // a tombstone
                    size--;
                    return values[slot];
                }
                if (free < 0 && stamps[slot] == -generation) {
                    free = slot;
                }
                slot = (slot + 1) & mask;
            }
            int at = free >= 0 ? free : slot;
            stamps[at] = generation;
            keys[at] = key;
            values[at] = value;
            size++;
            return -1;
        }
    }

    /**
     * Sets the facet's unit normal (away from the interior point) and offset; false when its
     * vertices are affinely dependent (the interior point lies on its plane).
     */
    private boolean plane(int f) {
        int v0 = vertexPoint[fVert[f * dim]] * dim;
        for (int r = 1; r < dim; r++) {
            int v = vertexPoint[fVert[f * dim + r]] * dim;
            for (int c = 0; c < dim; c++) {
                rows[r - 1][c] = pts[v + c] - pts[v0 + c];
            }
        }
        double[] nv = LinearAlgebra.nullVector(rows, dim);
        double b = 0;
        double side = 0;
        for (int c = 0; c < dim; c++) {
            b += nv[c] * pts[v0 + c];
            side += nv[c] * interior[c];
        }
        side -= b;
        if (!(Math.abs(side) > tolerance) || !Double.isFinite(b)) {
            return false;
        }
        if (side > 0) {
            for (int c = 0; c < dim; c++) {
                nv[c] = -nv[c];
            }
            b = -b;
        }
        System.arraycopy(nv, 0, fNorm, f * dim, dim);
        fOff[f] = b;
        return true;
    }
}
