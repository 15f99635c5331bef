package org.graspsim.world;

import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Pose;

/**
 * One rigid body to create: an instance of a prototype that has geometry.
 *
 * @param name the full hierarchical name ({@code hand/ff/distal}; a top-level instance's body is
 *     named after the instance)
 * @param prototype the prototype it was made from
 * @param pose the prototype origin's pose in the world frame at load time (cm)
 * @param isStatic whether the body is fixed in the world
 * @param where the instance declaration that made it
 */
public record BodyPlan(
        String name, Prototype prototype, Pose pose, boolean isStatic, SourceLocation where) {}
