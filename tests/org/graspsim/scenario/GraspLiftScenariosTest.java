package org.graspsim.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Optional;
import org.graspsim.scenario.CheckResult.Status;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Grasping and lifting the thesis's four objects (7.3.1), {@code scenarios/grasp-lift-*.xml},
 * in their quick form at the thesis's settings (1/500 s, 80 iterations): each object ends at
 * least 5 cm above the table and stays put in the hand.
 */
class GraspLiftScenariosTest {
    private static final Path ROOT = Path.of(System.getProperty("graspsim.root", "."));

    @ParameterizedTest(name = "{0}")
    @CsvSource({"grasp-lift-cube.xml, cube", "grasp-lift-block-small.xml, block-small",
        "grasp-lift-block-large.xml, block-large", "grasp-lift-long-cylinder.xml, long-cylinder"})
    void liftsTheObjectTenCentimetresAndHoldsIt(String file, String body) {
        Scenario s = ScenarioReader.read(ROOT.resolve("scenarios").resolve(file));
        assertEquals(0.002, s.stepLength(), 1e-12);
        assertEquals(80, s.solverIterations());
        ScenarioResult r;
        try (ScenarioRig rig = ScenarioRig.simulated(s, Optional.empty(), 1)) {
            r = ScenarioRunner.run(s, rig, true, line -> { });
        }
        assertTrue(r.passed(), () -> "criteria: " + r.checks());
        CheckResult lifted = r.checks().get(0);
        CheckResult held = r.checks().get(1);
        assertEquals(Status.PASS, lifted.status(), lifted.detail());
        assertEquals(Status.PASS, held.status(), held.detail());
        // the kinematic arm raises the horizontal palm by exactly 10 cm; the object rises with
        // it, less what it settled in the grasp while it was taken off the table (under 1 cm)
        assertTrue(lifted.value() >= 9 && lifted.value() <= 10.5,
                () -> body + " rose " + lifted.value() + " cm, expected 9 to 10.5");
        // during the 3 s quick hold it creeps less than 0.5 cm in the palm's frame (about 0.1)
        assertTrue(held.value() < 0.5,
                () -> body + " moved " + held.value() + " cm in the palm frame, expected < 0.5");
        double[] y = r.timeline().column(body + "_y_cm");
        assertEquals(lifted.value(), y[y.length - 1] - y[0], 0.05,
                "the timeline's last height agrees with the criterion");
    }
}
