package org.graspsim.sim;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Optional;
import org.graspsim.mesh.Bounds;
import org.graspsim.mesh.TriangleMesh;
import org.junit.jupiter.api.Test;

/**
 * The scene snapshot carries a soft body's deformed membrane (issue 19), so the viewer, which reads
 * snapshots on its own thread, draws the current node positions: worlds/soft-ball-pinched.xml, a
 * ball of radius 3 cm between two fixed walls whose faces are 4.4 cm apart.
 */
class SoftBodySnapshotTest {
    @Test
    void theSnapshotHoldsThePinchedBallsNodePositions() throws Exception {
        Simulator sim = SimulatedWorld.load(Path.of("worlds/soft-ball-pinched.xml")).simulator();
        sim.step(1.0);
        SceneSnapshot snap =
                SceneSnapshot.capture(sim, SceneSnapshot.Status.IDLE, Optional.empty());
        SceneBody ball = snap.body("ball").orElseThrow();
        TriangleMesh m = ball.deformed().orElseThrow();
        TriangleMesh now = sim.physics().body("ball").orElseThrow().deformedMesh().orElseThrow();
        assertEquals(now, m, "the snapshot is the membrane as the physics has it");
        assertEquals(642, m.vertexCount());
        Bounds b = m.bounds();
        double wide = b.max().x() - b.min().x();
        double tall = b.max().y() - b.min().y();
        // pinched from the unloaded 6 cm: the nodes sink about 0.26 cm into each fixed wall
        // (measured 4.93 cm across; docs/world-format.md); the membrane bulges along the walls
        assertTrue(wide < 5.2, "across the walls: " + wide + " cm");
        assertTrue(tall > wide + 1, "along the walls: " + tall + " cm, across " + wide + " cm");
        assertTrue(snap.body("left").orElseThrow().deformed().isEmpty(), "a rigid body has none");
    }
}
