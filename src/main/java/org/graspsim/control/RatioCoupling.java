package org.graspsim.control;

import org.graspsim.core.Checks;

/**
 * A linear coupling of two joints: the slave's target follows the master's, {@code slave =
 * ratio·master + offset}.
 *
 * @param ratio slave units per master unit (finite)
 * @param offset the slave target when the master is at 0 (slave unit, finite)
 */
public record RatioCoupling(double ratio, double offset) {
    /** Checks the components. */
    public RatioCoupling {
        Checks.finite(ratio, "ratio");
        Checks.finite(offset, "offset");
    }

    /**
     * The slave's target for a master target.
     *
     * @param master the master's target (finite)
     * @return ratio·master + offset
     */
    public double slaveTarget(double master) {
        return ratio * Checks.finite(master, "master") + offset;
    }
}
