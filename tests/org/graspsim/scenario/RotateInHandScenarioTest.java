package org.graspsim.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Optional;
import org.graspsim.scenario.CheckResult.Status;
import org.junit.jupiter.api.Test;

/**
 * The in-hand rotation of thesis 7.3.3 ({@code scenarios/rotate-in-hand.xml}) in its quick
 * form on the simulator: MF and the thumb grasp the cube in the palm-up hand, FF and RF lift
 * its sides, and it ends turned and held, farther from the palm.
 */
class RotateInHandScenarioTest {
    private static final Path FILE = Path.of(System.getProperty("graspsim.root", "."))
            .resolve("scenarios/rotate-in-hand.xml");

    @Test
    void turnsTheCubeInTheHandWithoutDroppingIt() {
        Scenario s = ScenarioReader.read(FILE);
        ScenarioResult r;
        try (ScenarioRig rig = ScenarioRig.simulated(s, Optional.empty(), 1)) {
            r = ScenarioRunner.run(s, rig, true, line -> { });
        }
        assertTrue(r.passed(), () -> "criteria: " + r.checks());
        CheckResult turned = r.checks().get(0);
        CheckResult held = r.checks().get(1);
        assertEquals(Status.PASS, turned.status());
        assertEquals(Status.PASS, held.status());
        // rolled about the MF-thumb pinch axis: about 67 deg at 1/500 s and 80 iterations
        // (neighbouring pushes and solver settings: 49..89 deg)
        assertTrue(turned.value() >= 40 && turned.value() <= 90,
                () -> "turned " + turned.value() + " deg, expected about 67");
        // the palm faces up (+y), so the cube's height is its distance from the palm: RF lifts
        // it about 2 cm off the fingers (thesis: "weiter von der Hand entfernt")
        double[] y = r.timeline().column("cube_y_cm");
        double rise = y[y.length - 1] - y[0];
        assertTrue(rise >= 1 && held.value() <= 3,
                () -> "the cube rose " + rise + " cm and moved " + held.value()
                        + " cm in the palm frame; expected about 2.2 and 2.3");
    }
}
