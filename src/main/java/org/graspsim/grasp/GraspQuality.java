package org.graspsim.grasp;

import java.util.Optional;

/**
 * The qualities of one grasp (Ferrari &amp; Canny 1992), all in the scaled wrench space
 * (forces per unit normal force, torques divided by the characteristic length ρ).
 *
 * @param contacts the number of contacts
 * @param edges the friction cone edges per contact (m)
 * @param wrenches the number of edge wrenches (the L1 hull's input points)
 * @param rank the rank of the grasp matrix G = [w_ij] (6 is needed for force closure)
 * @param forceClosure whether the origin lies strictly inside the L1 grasp wrench space, i.e.
 *     the contacts can resist every wrench
 * @param epsilonL1 the L1 epsilon: the smallest facet offset of conv(∪ w_ij); the radius of
 *     the largest origin-centred ball inside when positive, 0 for a wrench space of fewer than 6
 *     dimensions, negative (minus the largest facet violation) when the origin is outside
 * @param epsilonLinf the same for the L∞ wrench space conv(⊕_i {0, w_i1..w_im}); NaN when it
 *     was not computed (see {@code linfNote})
 * @param linfNote why the L∞ epsilon is missing (the Minkowski sum's size cap), empty otherwise
 * @param volumeL1 the 6-D volume of the L1 wrench space (0 when it is flat); depends on ρ
 * @param weakest the unit direction in wrench space along which the L1 wrench space reaches
 *     least far from the origin (the normal of the facet that sets epsilonL1, or a direction
 *     the contacts cannot produce at all when the space is flat)
 * @param facets the L1 hull's facet count
 */
public record GraspQuality(
        int contacts, int edges, int wrenches, int rank, boolean forceClosure, double epsilonL1,
        double epsilonLinf, String linfNote, double volumeL1, Wrench weakest, int facets) {

    /** @return the L∞ epsilon, if it was computed */
    public Optional<Double> linf() {
        return Double.isNaN(epsilonLinf) ? Optional.empty() : Optional.of(epsilonLinf);
    }
}
