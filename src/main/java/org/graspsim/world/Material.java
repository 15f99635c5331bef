package org.graspsim.world;

/**
 * Surface properties of a body (thesis 2.4.2, 2.4.3).
 *
 * @param friction Coulomb friction coefficient, >= 0 (JBullet combines two bodies' values by
 *     multiplying them)
 * @param restitution coefficient of restitution 0..1 (combined by multiplying)
 */
public record Material(double friction, double restitution) {
    /** The default: friction 0.5, restitution 0. */
    public static final Material DEFAULT = new Material(0.5, 0.0);
}
