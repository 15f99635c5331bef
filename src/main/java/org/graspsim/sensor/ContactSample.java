package org.graspsim.sensor;

import java.util.Objects;
import org.graspsim.core.Checks;
import org.graspsim.core.math.Vec3;

/**
 * One contact point acting on a body, in that body's frame, as a tactile sensor sees it.
 *
 * @param position the contact point (cm, body frame)
 * @param normal the unit direction in which the contact pushes on this body, i.e. pointing INTO
 *     this body (body frame; length 1 within 1e-6)
 * @param force the normal force magnitude (N, >= 0)
 */
public record ContactSample(Vec3 position, Vec3 normal, double force) {
    /** Checks the components. */
    public ContactSample {
        Objects.requireNonNull(position, "position");
        Objects.requireNonNull(normal, "normal");
        if (!position.isFinite()) {
            throw new IllegalArgumentException("position must be finite, was " + position);
        }
        TactileMath.requireUnit(normal, "normal");
        Checks.nonNegative(force, "force");
    }
}
