package org.graspsim.world;

import java.util.List;
import java.util.Optional;
import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;

/**
 * An instance (thesis 6.1.2): a named use of a prototype, placed by position and rotation or
 * through its base connector.
 *
 * @param name the instance's local name (a path segment: no '/')
 * @param prototype the prototype's name
 * @param position the prototype origin in the parent's frame, cm, if given
 * @param rotation the rotation ("rotationaxis ax ay az degrees") in the parent's frame, if given
 * @param connections its connections to other instances
 * @param isStatic a static override from the instance (null-free: empty means "as the prototype")
 * @param where where it was declared
 */
public record InstanceSpec(
        String name,
        String prototype,
        Optional<Vec3> position,
        Optional<Quat> rotation,
        List<ConnectionSpec> connections,
        Optional<Boolean> isStatic,
        SourceLocation where) {
    /** Copies the list. */
    public InstanceSpec {
        connections = List.copyOf(connections);
    }
}
