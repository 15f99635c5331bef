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
        assertTrue(md.contains("fig. 7.8") && md.contains("fig. 7.9"), md);
        assertPng(dir.resolve("slide-vs-timestep.png"));
        assertPng(dir.resolve("slide-vs-iterations.png"));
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
