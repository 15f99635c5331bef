package org.graspsim.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The benchmark runs and writes its metrics (the figures themselves are not asserted). */
class BenchCommandTest {
    @TempDir
    Path dir;

    @Test
    void writesEveryMetricToBenchCsv() throws IOException {
        Path world = dir.resolve("w.xml");
        Files.writeString(world, """
                <world>
                  <prototype name="floor" static="true"><geometry type="box"><size>50 2 50</size></geometry></prototype>
                  <prototype name="cube"><geometry type="box"><size>4 4 4</size><mass>20</mass></geometry></prototype>
                  <instance name="floor" prototype="floor"><position>0 -1 0</position></instance>
                  <instance name="cube" prototype="cube"><position>0 2 0</position></instance>
                </world>
                """);
        CommandLineTest.Result r = CommandLineTest.run("bench", "--free-world", world.toString(),
                "--contact-world", world.toString(), "--runs", "1", "--seconds", "0.1",
                "--recording-seconds", "2", "--out", dir.toString());
        assertEquals(0, r.code(), r.err());
        List<String> lines = Files.readAllLines(dir.resolve("bench.csv"));
        assertEquals("metric,value,unit", lines.get(0));
        for (String metric : List.of("steps_per_second_free", "steps_per_second_contact",
                "overhead_fraction", "mesh_100k_load_seconds", "grasp_quality_ms",
                "recording_10min_memory_mb")) {
            assertTrue(lines.stream().anyMatch(l -> l.startsWith(metric + ",")), metric);
        }
        double overhead = lines.stream().filter(l -> l.startsWith("overhead_fraction,"))
                .mapToDouble(l -> Double.parseDouble(l.split(",")[1])).findFirst().orElseThrow();
        assertTrue(overhead >= 0 && overhead < 1, "a fraction: " + overhead);
    }
}
