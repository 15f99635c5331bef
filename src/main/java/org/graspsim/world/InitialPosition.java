package org.graspsim.world;

import java.util.Objects;
import org.graspsim.core.SourceLocation;

/**
 * A start position for one joint, given by the world's {@code <pose>}: it overrides the {@code
 * initial} of the {@code <connectTo>} that makes the joint, so that instances of a shared
 * prototype (the four fingers of a hand) can start in different poses.
 *
 * @param joint the joint's full name, e.g. {@code hand/ff/J3}
 * @param value the joint's position at load: degrees for a hinge, cm for a slider (finite)
 * @param where where it was declared
 */
public record InitialPosition(String joint, double value, SourceLocation where) {
    /** Checks the arguments. */
    public InitialPosition {
        Objects.requireNonNull(joint, "joint");
        Objects.requireNonNull(where, "where");
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException("initial position of " + joint
                    + " must be finite, was " + value);
        }
    }
}
