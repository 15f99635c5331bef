package org.graspsim.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Optional;
import org.graspsim.scenario.CheckResult.Status;
import org.junit.jupiter.api.Test;

/**
 * The thesis's stacking (7.3.2) and through-the-hole (7.3.4) manipulations,
 * {@code scenarios/stack.xml} and {@code scenarios/through-hole.xml}, in their quick form at
 * the thesis's settings (1/500 s, 80 iterations): they pass, and the cube ends where the
 * geometry of the objects says it must.
 */
class StackThroughHoleScenariosTest {
    private static final Path ROOT = Path.of(System.getProperty("graspsim.root", "."));

    private static ScenarioResult runQuick(String file) {
        Scenario s = ScenarioReader.read(ROOT.resolve(file));
        assertEquals(0.002, s.stepLength(), 1e-12);
        assertEquals(80, s.solverIterations());
        try (ScenarioRig rig = ScenarioRig.simulated(s, Optional.empty(), 1)) {
            return ScenarioRunner.run(s, rig, true, line -> { });
        }
    }

    private static double last(ScenarioResult r, String column) {
        double[] v = r.timeline().column(column);
        return v[v.length - 1];
    }

    @Test
    void theCubeEndsRestingOnTheSmallBlock() {
        ScenarioResult r = runQuick("scenarios/stack.xml");
        CheckResult rests = r.checks().get(0);
        assertEquals(Status.PASS, rests.status(), rests.detail());
        // block: four cylinders 5 cm tall, centre 2.5 cm above the table; cube: 4 cm edge
        assertEquals(2.5 + 2.0, rests.value(), 0.05, "cube centre above the block's, cm");
        assertEquals(72 + 5 + 2, last(r, "cube_y_cm"), 0.05, "cube centre on the block's top");
        double dx = last(r, "cube_x_cm") - last(r, "block-small_x_cm");
        double dz = last(r, "cube_z_cm") - last(r, "block-small_z_cm");
        // the block's top spans +-2.4 cm; a cube resting flat has its centre well inside it
        assertTrue(Math.hypot(dx, dz) < 1.5,
                "cube centre " + Math.hypot(dx, dz) + " cm from the block's axis");
        assertTrue(r.passed());
    }

    @Test
    void thePushedCubeCrossesThePlateInsideTheHoleAndDropsBeyondIt() {
        ScenarioResult r = runQuick("scenarios/through-hole.xml");
        CheckResult through = r.checks().get(0);
        assertEquals(Status.PASS, through.status(), through.detail());
        // hole 5 cm, cube 4 cm: the sides leave 0.5 cm, so the centre passes within that
        assertTrue(through.value() < 0.5, "crossed " + through.value() + " cm off centre");
        // beyond the plate (its far face 0.5 cm past its plane), down on the table
        assertTrue(last(r, "cube_z_cm") > last(r, "plate_z_cm") + 2.5,
                "cube z " + last(r, "cube_z_cm") + " vs plate z " + last(r, "plate_z_cm"));
        assertEquals(72 + 2, last(r, "cube_y_cm"), 0.05, "cube resting on the table");
        assertTrue(r.passed());
    }
}
