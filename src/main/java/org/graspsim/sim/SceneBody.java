package org.graspsim.sim;

import java.util.Optional;
import org.graspsim.core.math.Pose;
import org.graspsim.mesh.TriangleMesh;

/**
 * One body's pose in a {@link SceneSnapshot}.
 *
 * @param name the body's full name ({@code hand/ff/distal})
 * @param prototype the name of the prototype it was made from (for its geometry and colour)
 * @param pose the body frame (centre of mass, principal axes) in the world, cm
 * @param prototypePose the prototype origin's pose in the world, cm: the frame its geometry blocks
 *     are given in
 * @param isStatic whether the body is fixed in the world
 * @param dynamic whether the body moves by the physics (not static, not kinematic), so it can be
 *     dragged
 * @param deformed a soft body's membrane at this instant (issue 19): its triangles on the current
 *     node positions, world frame, cm (drawn instead of the prototype's rest shape); empty for a
 *     rigid body and in scenes read back from a recording (which holds poses only)
 */
public record SceneBody(
        String name,
        String prototype,
        Pose pose,
        Pose prototypePose,
        boolean isStatic,
        boolean dynamic,
        Optional<TriangleMesh> deformed) {
    /** Checks that the membrane is given or empty. */
    public SceneBody {
        java.util.Objects.requireNonNull(deformed, "deformed");
    }

    /**
     * A rigid body's entry (no membrane).
     *
     * @param name the body's full name
     * @param prototype its prototype's name
     * @param pose the body frame in the world, cm
     * @param prototypePose the prototype origin's pose in the world, cm
     * @param isStatic whether the body is fixed in the world
     * @param dynamic whether the body moves by the physics
     */
    public SceneBody(
            String name,
            String prototype,
            Pose pose,
            Pose prototypePose,
            boolean isStatic,
            boolean dynamic) {
        this(name, prototype, pose, prototypePose, isStatic, dynamic, Optional.empty());
    }
}
