package org.graspsim.experiment;

import static org.graspsim.experiment.ResultsFiles.assertPng;
import static org.graspsim.experiment.ResultsFiles.row;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.Contact;
import org.graspsim.sim.devices.SimulatedWorld;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class GraspSlipTest {
    @TempDir Path dir;

    private static final Path FIXTURES = Path.of(System.getProperty("graspsim.root", "."))
            .resolve("tests/resources/experiment/worlds");

    @Test
    void anObjectAtRestBesideTheHandDoesNotSlide() throws IOException {
        ExperimentRun run = new ExperimentRun(new GraspSlipExperiment(),
                new ExperimentSettings(true, dir, FIXTURES), new PrintWriter(new StringWriter()));
        new GraspSlipExperiment().run(run);
        assertEquals(Outcome.PASSED, run.finish());
        List<ResultsFiles.Row> rows = ResultsFiles.results(dir);
        ResultsFiles.Row still = row(rows, "slide_arm_still", "500 steps/s, 80 iterations");
        assertEquals("pass", still.pass());
        assertEquals("cm", still.unit());
        assertTrue(still.number() < 0.05, "resting on a static shelf: " + still);
        assertEquals(1, rows.size(), "no arm in the fixture, so no arm-moving rows: " + rows);
        String md = Files.readString(dir.resolve("report.md"));
        assertTrue(md.contains("no arm joint `arm/S2`"), md);
        // the stand-in's object rests on a shelf, away from the hand: it counts as not held
        assertTrue(md.contains("Fell out of the hand (no contact with it at the end), arm still:"
                + " 500 steps/s, 80 iterations."), md);
        assertTrue(md.contains("fig. 7.8") && md.contains("fig. 7.9"), md);
        assertPng(dir.resolve("slide-vs-timestep.png"));
        assertPng(dir.resolve("slide-vs-iterations.png"));
    }

    @Test
    void theRealGraspHoldsItsBlockAtTheThesisSettingsWithTheArmStillAndMoving()
            throws IOException {
        // worlds/grasp-fig7.7.xml, quick form: 2 s arm still, 2 s with S2 swinging to -10 deg
        // at 1 s, both at 1/500 s and 80 iterations. Measured: 0.30 cm still, 0.31 cm moving
        // (the full 6 s: 0.31 and 0.54 cm); criterion < 1 cm arm still
        ExperimentRun run = new ExperimentRun(new GraspSlipExperiment(),
                new ExperimentSettings(true, dir, ResultsFiles.WORLDS),
                new PrintWriter(new StringWriter()));
        new GraspSlipExperiment().run(run);
        assertEquals(Outcome.PASSED, run.finish());
        List<ResultsFiles.Row> rows = ResultsFiles.results(dir);
        ResultsFiles.Row still = row(rows, "slide_arm_still", "500 steps/s, 80 iterations");
        assertEquals("pass", still.pass());
        assertTrue(still.number() < GraspSlipExperiment.HELD, "arm still: " + still);
        ResultsFiles.Row moving = row(rows, "slide_arm_moving", "500 steps/s, 80 iterations");
        assertTrue(moving.number() < GraspSlipExperiment.HELD, "arm moving: " + moving);
        String md = Files.readString(dir.resolve("report.md"));
        assertTrue(md.contains("arm still: none; arm moving: none."), "held in both: " + md);
    }

    @Test
    void theGraspOfFig77IsAFourFingerPrecisionGraspFromTheFirstStep() {
        SimulatedWorld w = SimulatedWorld.load(ResultsFiles.WORLDS.resolve(
                GraspSlipExperiment.WORLD));
        w.simulator().step(0.02);
        Set<String> touching = new TreeSet<>();
        for (Contact c : w.physics().contacts()) {
            if (c.bodyA().equals(GraspSlip.OBJECT) || c.bodyB().equals(GraspSlip.OBJECT)) {
                touching.add(c.bodyA().equals(GraspSlip.OBJECT) ? c.bodyB() : c.bodyA());
            }
        }
        // the thumb and three fingers touch it with their fingertips, and nothing else does
        assertEquals(Set.of("hand/th/distal", "hand/ff/distal", "hand/mf/distal",
                "hand/rf/distal"), touching);
        assertTrue(GraspSlip.hasArm(w), "the arm is there for the arm-moving series");
        // the palm faces down: gravity runs along the held faces (the hand's z, out of the
        // palm), not into them
        Vec3 out = w.physics().body("hand").orElseThrow().prototypePose()
                .transformVector(Vec3.Z);
        assertTrue(out.dot(new Vec3(0, -1, 0)) > 0.999, "palm normal " + out);
    }

    @Test
    void withoutItsWorldTheCriterionIsNotRunAndTheExitCodeSaysSo() throws IOException {
        Path empty = Files.createDirectories(dir.resolve("no-worlds"));
        ResultsFiles.Run run = ResultsFiles.quick("grasp-slip", dir.resolve("out"), empty);
        assertEquals(1, run.code(), run.out() + run.err());
        ResultsFiles.Row r = row(ResultsFiles.results(dir.resolve("out")), "slide_arm_still",
                "500 steps/s, 80 iterations");
        assertEquals("not-run", r.pass());
        assertTrue(Files.readString(dir.resolve("out/report.md"))
                .contains("grasp-fig7.7.xml does not exist yet"));
    }
}
