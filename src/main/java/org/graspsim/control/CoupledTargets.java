package org.graspsim.control;

/**
 * The targets for the two joints J1 (distal) and J2 (middle) of a Shadow finger.
 *
 * @param j1 the J1 target (deg)
 * @param j2 the J2 target (deg), >= j1
 */
public record CoupledTargets(double j1, double j2) {
    /**
     * The J0 value these targets make.
     *
     * @return j1 + j2 (deg)
     */
    public double j0() {
        return j1 + j2;
    }
}
