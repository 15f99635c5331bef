package org.graspsim.experiment;

import static org.graspsim.experiment.ResultsFiles.assertPng;
import static org.graspsim.experiment.ResultsFiles.row;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ArmSwingTest {
    @TempDir Path dir;

    @Test
    void quickRunMeetsTheThesisAt500StepsPerSecondAndReportsBesideIt() throws IOException {
        ResultsFiles.Run run = ResultsFiles.quick("arm-swing", dir);
        assertEquals(0, run.code(), run.out() + run.err());
        List<ResultsFiles.Row> rows = ResultsFiles.results(dir);
        ResultsFiles.Row criterion = row(rows, "ffj3_max_error", "500 steps/s, 80 iterations");
        assertEquals("arm-swing", criterion.experiment());
        assertEquals("deg", criterion.unit());
        assertEquals(0.2, Double.parseDouble(criterion.thesisValue()));
        assertEquals("pass", criterion.pass());
        assertTrue(criterion.number() > 0 && criterion.number() <= 0.2, criterion.toString());
        ResultsFiles.Row at100 = row(rows, "ffj3_max_error", "100 steps/s, 80 iterations");
        assertEquals(4.17, Double.parseDouble(at100.thesisValue()));
        assertEquals("", at100.pass(), "compared, not a criterion");
        assertTrue(at100.number() > criterion.number(),
                "longer steps, larger error: " + at100 + " vs " + criterion);
        row(rows, "ffj3_max_error", "500 steps/s, 20 iterations");
        assertEquals(3, rows.size(), rows.toString());

        String md = Files.readString(dir.resolve("report.md"));
        assertTrue(md.contains("4.170") && md.contains("0.200 deg"), md);
        assertTrue(md.contains("fig. 7.4") && md.contains("fig. 7.5") && md.contains("fig. 7.6"),
                md);
        for (String png : List.of("error-vs-timestep", "error-vs-iterations",
                "error-over-time")) {
            assertPng(dir.resolve(png + ".png"));
        }
        List<String> sweep = Files.readAllLines(dir.resolve("error-vs-timestep.csv"));
        assertEquals("steps_per_second,iterations,ffj3_max_error_deg,at_time_s", sweep.get(0));
        assertEquals(3, sweep.size(), "header, 100 and 500 steps/s");
        List<String> timeline = Files.readAllLines(dir.resolve("error-over-time-500.csv"));
        assertEquals(1 + 1500, timeline.size(), "from 0.5 s to 3.5 s at 500 steps/s");
    }
}
