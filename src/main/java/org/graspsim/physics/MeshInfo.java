package org.graspsim.physics;

import java.nio.file.Path;
import java.util.List;
import org.graspsim.core.Problem;

/**
 * What was made of one mesh geometry block, for the load report.
 *
 * @param file the mesh file
 * @param vertices vertex count of the mesh as read
 * @param triangles triangle count after dropping degenerate ones
 * @param degenerate degenerate triangles dropped
 * @param collision how it collides: "hull", "concave-gimpact" (dynamic) or "concave-bvh" (static)
 * @param chosenAutomatically whether {@code collision="auto"} chose it by the convexity test
 * @param hullPoints the simplified hull's point count (0 for concave collision)
 * @param hullTolerance the largest distance of a mesh point outside the simplified hull, cm
 * @param surfaceMethod whether the mass properties come from the thesis's surface method (6.2)
 *     because the mesh is not closed
 * @param warnings the reader's warnings
 * @param prepareSeconds wall time to read (or take from this build's cache) and prepare it, s
 */
public record MeshInfo(
        Path file,
        int vertices,
        int triangles,
        int degenerate,
        String collision,
        boolean chosenAutomatically,
        int hullPoints,
        double hullTolerance,
        boolean surfaceMethod,
        List<Problem> warnings,
        double prepareSeconds) {
    /** Copies the list. */
    public MeshInfo {
        warnings = List.copyOf(warnings);
    }
}
