package org.graspsim.scenario;

import java.util.Objects;
import org.graspsim.core.SourceLocation;

/**
 * One joint's target at the end of a {@link Phase.Move}.
 *
 * @param joint the joint's robot name, e.g. "FFJ0", "S2"
 * @param angle the target, degrees
 * @param where the element
 */
public record TargetSetting(String joint, double angle, SourceLocation where) {
    /** Checks the components. */
    public TargetSetting {
        Objects.requireNonNull(joint, "joint");
        Objects.requireNonNull(where, "where");
    }
}
