package org.graspsim.world;

/**
 * Surface properties of a body (thesis 2.4.2, 2.4.3; static and kinetic friction: issue 19).
 *
 * @param friction the static friction coefficient μs, >= 0: a contact that does not slide holds
 *     up to μs·N (JBullet combines two bodies' values by multiplying them). With a single
 *     {@code <friction>0.5</friction>} it is also the kinetic one.
 * @param restitution coefficient of restitution 0..1 (combined by multiplying)
 * @param kineticFriction the kinetic friction coefficient μk, 0..μs: a sliding contact is
 *     braked by μk·N (combined by multiplying, like μs)
 */
public record Material(double friction, double restitution, double kineticFriction) {
    /** The default: friction 0.5 (static and kinetic), restitution 0. */
    public static final Material DEFAULT = new Material(0.5, 0.0);

    /**
     * A material whose static and kinetic friction coefficients are the same.
     *
     * @param friction the friction coefficient, >= 0
     * @param restitution coefficient of restitution 0..1
     */
    public Material(double friction, double restitution) {
        this(friction, restitution, friction);
    }

    /**
     * Tells whether static and kinetic friction differ (only then does the physics switch the
     * contact friction by slip state).
     *
     * @return true when μk != μs
     */
    public boolean hasKineticFriction() {
        return kineticFriction != friction;
    }
}
