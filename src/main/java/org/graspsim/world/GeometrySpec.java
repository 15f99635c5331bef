package org.graspsim.world;

import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Pose;

/**
 * One geometry block of a prototype (thesis 6.1.3, listing 6.2).
 *
 * @param shape the shape and its dimensions
 * @param mass mass in g (> 0; ignored for static bodies)
 * @param pose the shape's frame in the prototype's frame (position cm, rotation)
 * @param where where it was declared
 */
public record GeometrySpec(Shape shape, double mass, Pose pose, SourceLocation where) {}
