package org.graspsim.mesh;

import static org.graspsim.mesh.Fixtures.assertRelative;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The benchmark's path on a 100,000-triangle OFF: read, mass properties, convexity, hull. */
class LargeMeshTest {
    @Test
    void preparesA100kTriangleSphere(@TempDir Path dir) {
        Path file = dir.resolve("sphere.off");
        SampleMeshes.main(new String[] {file.toString(), "100000", "5"});
        MeshLoad load = MeshFiles.read(file);
        assertEquals(100_000, load.mesh().triangleCount());
        assertEquals(0, load.warnings().size(), load.warnings().toString());
        MassProperties mp = MassProperties.of(load.mesh(), 100);
        assertEquals(MassProperties.Method.SOLID, mp.method());
        assertRelative(4.0 / 3 * Math.PI * 125, mp.volume(), 1e-3, "volume");
        Convexity c = Convexity.of(load.mesh());
        assertTrue(c.convex(), c.reason());
        ConvexHull hull = ConvexHull.simplified(load.mesh().usedVertices());
        assertTrue(hull.vertices().size() <= ConvexHull.DEFAULT_MAX_VERTICES);
        assertTrue(hull.tolerance() < 8 * 5.0 / 64, "tolerance " + hull.tolerance());
    }
}
