package org.graspsim.grasp;

import java.util.List;

/** Small dense linear algebra for the grasp analysis (Gaussian elimination with pivoting). */
final class LinearAlgebra {
    private LinearAlgebra() {}

    static double dot(double[] a, double[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            s += a[i] * b[i];
        }
        return s;
    }

    static double norm(double[] a) {
        return Math.sqrt(dot(a, a));
    }

    /**
     * The determinant by LU with partial pivoting.
     *
     * @param m a square matrix (overwritten)
     * @return det m
     */
    /**
     * The part of {@code x − origin} orthogonal to an orthonormal basis (Gram–Schmidt, two passes
     * for round-off).
     *
     * @param x the point
     * @param origin the flat's origin
     * @param basis orthonormal vectors of x's length
     * @return a new vector
     */
    static double[] residual(double[] x, double[] origin, List<double[]> basis) {
        double[] r = new double[x.length];
        for (int c = 0; c < x.length; c++) {
            r[c] = x[c] - origin[c];
        }
        for (int pass = 0; pass < 2; pass++) {
            for (double[] b : basis) {
                double s = dot(r, b);
                for (int c = 0; c < r.length; c++) {
                    r[c] -= s * b[c];
                }
            }
        }
        return r;
    }

    /**
     * The coordinate axis with the largest part orthogonal to an orthonormal basis, that part (not
     * normalised).
     *
     * @param dim the dimension
     * @param basis orthonormal vectors, fewer than dim
     * @return a new vector
     */
    static double[] mostOrthogonalAxis(int dim, List<double[]> basis) {
        double[] best = null;
        double bestNorm = -1;
        for (int axis = 0; axis < dim; axis++) {
            double[] e = new double[dim];
            e[axis] = 1;
            double[] r = residual(e, new double[dim], basis);
            double n = norm(r);
            if (n > bestNorm) {
                bestNorm = n;
                best = r;
            }
        }
        return best;
    }

    static double determinant(double[][] m) {
        int n = m.length;
        double det = 1;
        for (int k = 0; k < n; k++) {
            int piv = k;
            for (int r = k + 1; r < n; r++) {
                if (Math.abs(m[r][k]) > Math.abs(m[piv][k])) {
                    piv = r;
                }
            }
            if (m[piv][k] == 0) {
                return 0;
            }
            if (piv != k) {
                double[] t = m[piv];
                m[piv] = m[k];
                m[k] = t;
                det = -det;
            }
            double d = m[k][k];
            det *= d;
            for (int r = k + 1; r < n; r++) {
                double f = m[r][k] / d;
                if (f != 0) {
                    for (int c = k + 1; c < n; c++) {
                        m[r][c] -= f * m[k][c];
                    }
                }
            }
        }
        return det;
    }

    /**
     * A unit vector x with {@code rows · x = 0} for a (dim-1)×dim matrix of full row rank, by
     * elimination with full pivoting.
     *
     * @param rows the matrix (overwritten)
     * @param dim the column count
     * @return the unit null vector
     */
    static double[] nullVector(double[][] rows, int dim) {
        int m = rows.length;
        int[] col = new int[dim];
        for (int c = 0; c < dim; c++) {
            col[c] = c;
        }
        for (int k = 0; k < m; k++) {
            int pr = k;
            int pc = k;
            double best = -1;
            for (int r = k; r < m; r++) {
                for (int c = k; c < dim; c++) {
                    double a = Math.abs(rows[r][col[c]]);
                    if (a > best) {
                        best = a;
                        pr = r;
                        pc = c;
                    }
                }
            }
            double[] t = rows[pr];
            rows[pr] = rows[k];
            rows[k] = t;
            int tc = col[pc];
            col[pc] = col[k];
            col[k] = tc;
            double d = rows[k][col[k]];
            if (d == 0) {
                continue;
            }
            for (int r = k + 1; r < m; r++) {
                double f = rows[r][col[k]] / d;
                if (f != 0) {
                    for (int c = k; c < dim; c++) {
                        rows[r][col[c]] -= f * rows[k][col[c]];
                    }
                }
            }
        }
        double[] x = new double[dim];
        // free variables: columns m..dim-1 in pivot order; set the first free to 1
        x[col[m]] = 1;
        for (int k = m - 1; k >= 0; k--) {
            double s = 0;
            for (int c = k + 1; c < dim; c++) {
                s += rows[k][col[c]] * x[col[c]];
            }
            double d = rows[k][col[k]];
            x[col[k]] = d == 0 ? 0 : -s / d;
        }
        double n = norm(x);
        for (int c = 0; c < dim; c++) {
            x[c] /= n;
        }
        return x;
    }

    /**
     * The rank of a set of vectors (their linear span's dimension) by Gram–Schmidt with
     * re-orthogonalisation.
     *
     * @param vectors the vectors, all of length dim
     * @param dim their length
     * @param tolerance a residual at or below this counts as dependent
     * @return the rank, 0..dim
     */
    static int rank(double[][] vectors, int dim, double tolerance) {
        int n = vectors.length;
        double[][] r = new double[n][];
        for (int i = 0; i < n; i++) {
            r[i] = vectors[i].clone();
        }
        double[][] basis = new double[dim][];
        boolean[] taken = new boolean[n];
        int rank = 0;
        while (rank < dim) {
            int best = -1;
            double bestNorm = tolerance;
            for (int i = 0; i < n; i++) {
                if (!taken[i]) {
                    double len = norm(r[i]);
                    if (len > bestNorm) {
                        bestNorm = len;
                        best = i;
                    }
                }
            }
            if (best < 0) {
                break;
            }
            taken[best] = true;
            double[] b = r[best];
            // re-orthogonalise the chosen residual against the basis once more
            for (int k = 0; k < rank; k++) {
                double s = dot(b, basis[k]);
                for (int c = 0; c < dim; c++) {
                    b[c] -= s * basis[k][c];
                }
            }
            double len = norm(b);
            if (!(len > tolerance)) {
                continue;
            }
            for (int c = 0; c < dim; c++) {
                b[c] /= len;
            }
            basis[rank++] = b;
            for (int i = 0; i < n; i++) {
                if (!taken[i]) {
                    double s = dot(r[i], b);
                    for (int c = 0; c < dim; c++) {
                        r[i][c] -= s * b[c];
                    }
                }
            }
        }
        return rank;
    }
}
