package org.graspsim.sweep;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A sweep's variants give the same results whichever worker ran them and the same as each variant
 * run alone with {@code graspsim scenario --set}: the criteria's values as written, and the
 * timeline file byte for byte (its SHA-256).
 */
class SweepDeterminismTest {
    @TempDir Path dir;

    private static final String SWEEP =
            """
            <sweep name="tiny">
              <scenario file="s.xml"/>
              <design type="grid"/>
              <parameter path="instance[dropper].position.x" op="add"><values>0 4</values></parameter>
              <parameter path="prototype[crate].mass" op="scale"><values>1 1.5</values></parameter>
              <parameter path="instance[dropper].rotation.y" op="add"><values>10</values></parameter>
              <parameter path="pose[hand/ffJ3]"><values>5</values></parameter>
              <parameter path="iterations"><values>20</values></parameter>
              <parameter path="phase[3].duration"><values>0.5</values></parameter>
            </sweep>
            """;

    @Test
    void everyWorkerAndTheScenarioCommandAgree() throws IOException {
        Path scenario = SweepFixture.write(dir);
        Path sweep = Files.writeString(dir.resolve("tiny.xml"), SWEEP);
        SweepFixture.Run two =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--workers",
                        "2",
                        "--out",
                        dir.resolve("two").toString());
        assertEquals(0, two.code(), two.err());
        SweepFixture.Run one =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--workers",
                        "1",
                        "--out",
                        dir.resolve("one").toString());
        assertEquals(0, one.code(), one.err());

        List<String> header = header(dir.resolve("two/results.csv"));
        Map<Integer, List<String>> a = rows(dir.resolve("two/results.csv"));
        Map<Integer, List<String>> b = rows(dir.resolve("one/results.csv"));
        assertEquals(4, a.size());
        assertEquals(a.keySet(), b.keySet());
        int wall = header.indexOf("wall_s");
        int worker = header.indexOf("worker");
        int sha = header.indexOf("timeline_sha256");
        int changes = header.indexOf("changes");
        int pass = header.indexOf("pass");
        for (int i : a.keySet()) {
            List<String> x = new ArrayList<>(a.get(i));
            List<String> y = new ArrayList<>(b.get(i));
            for (int c : List.of(wall, worker)) {
                x.set(c, "");
                y.set(c, "");
            }
            assertEquals(x, y, "variant " + i + " differs between 2 workers and 1");
            assertEquals(64, a.get(i).get(sha).length());
        }
        // both workers took part
        assertEquals(2, a.values().stream().map(r -> r.get(worker)).distinct().count());
        // the dropper 4 cm off the hole's centre lands on the plate: two pass, two fail
        assertEquals(
                List.of("pass", "pass", "fail", "fail"),
                a.values().stream().map(r -> r.get(pass)).toList().stream()
                        .sorted((p, q) -> q.compareTo(p))
                        .toList(),
                Files.readString(dir.resolve("two/results.csv")));

        String through = "dropper passed through sieve";
        assertTrue(header.stream().anyMatch(h -> h.startsWith("dropper")), header.toString());
        for (int i : a.keySet()) {
            List<String> row = a.get(i);
            List<String> args =
                    new ArrayList<>(
                            List.of(
                                    "scenario",
                                    scenario.toString(),
                                    "--out",
                                    dir.resolve("alone" + i).toString()));
            for (String c : row.get(changes).split(" ")) {
                args.addAll(List.of("--set", c));
            }
            SweepFixture.Run alone = SweepFixture.main(args.toArray(String[]::new));
            assertEquals(row.get(pass).equals("pass") ? 0 : 1, alone.code(), alone.err());
            byte[] timeline = Files.readAllBytes(dir.resolve("alone" + i + "/s.csv"));
            assertEquals(
                    row.get(sha),
                    VariantRunner.sha256(timeline),
                    "variant " + i + ": the timeline differs from graspsim scenario's");
            // every criterion's value as graspsim scenario writes it
            for (List<String> r : csv(dir.resolve("alone" + i + "/results.csv"))) {
                int col = header.indexOf(r.get(1));
                assertTrue(col >= 0, r.get(1) + " not in " + header);
                assertEquals(r.get(3), row.get(col), "variant " + i + ", " + r.get(1));
            }
        }
        assertFalse(through.isEmpty());
        String report = Files.readString(dir.resolve("two/report.md"));
        assertTrue(report.contains("| s | 4 | 2 | 50 % |"), report);
        assertTrue(Files.size(dir.resolve("two/heatmap-s.png")) > 1000);
        assertTrue(
                Files.size(dir.resolve("two/success-vs-instance_dropper_.position.x.png")) > 1000);
    }

    private static final String ENGINES =
            """
            <sweep name="engines">
              <scenario file="s.xml"/>
              <parameter path="engine"><values>jbullet bullet3</values></parameter>
              <parameter path="instance[dropper].position.x" op="add"><values>0 4</values></parameter>
            </sweep>
            """;

    /**
     * A sweep over both engines: each row names its engine, and {@code graspsim scenario --engine E
     * --set ...} with the row's engine and changes gives its criteria and, byte for byte, its
     * timeline; the report's table has a line per target and engine.
     */
    @Test
    void aTwoEngineSweepAgreesWithTheScenarioCommandOnEachEngine() throws IOException {
        Path scenario = SweepFixture.write(dir);
        Path sweep = Files.writeString(dir.resolve("engines.xml"), ENGINES);
        Path out = dir.resolve("engines");
        SweepFixture.Run run =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--quick",
                        "--workers",
                        "2",
                        "--out",
                        out.toString());
        assertEquals(0, run.code(), run.err());
        List<String> header = header(out.resolve("results.csv"));
        assertEquals(
                List.of(
                        "variant",
                        "target",
                        "repetition",
                        "engine",
                        "instance[dropper].position.x+"),
                header.subList(0, 5));
        Map<Integer, List<String>> rows = rows(out.resolve("results.csv"));
        assertEquals(4, rows.size());
        int engine = header.indexOf("engine");
        int sha = header.indexOf("timeline_sha256");
        int changes = header.indexOf("changes");
        int pass = header.indexOf("pass");
        assertEquals(
                List.of("jbullet", "jbullet", "bullet3", "bullet3"),
                rows.values().stream().map(r -> r.get(engine)).toList());
        // the same changes on the two engines give two different timelines
        assertEquals(rows.get(1).get(changes), rows.get(3).get(changes));
        assertNotEquals(rows.get(1).get(sha), rows.get(3).get(sha));
        for (int i : rows.keySet()) {
            List<String> row = rows.get(i);
            List<String> args =
                    new ArrayList<>(
                            List.of(
                                    "scenario",
                                    scenario.toString(),
                                    "--quick",
                                    "--engine",
                                    row.get(engine),
                                    "--out",
                                    dir.resolve("alone" + i).toString()));
            for (String c : row.get(changes).split(" ")) {
                args.addAll(List.of("--set", c));
            }
            SweepFixture.Run alone = SweepFixture.main(args.toArray(String[]::new));
            assertEquals(row.get(pass).equals("pass") ? 0 : 1, alone.code(), alone.err());
            assertEquals(
                    row.get(sha),
                    VariantRunner.sha256(Files.readAllBytes(dir.resolve("alone" + i + "/s.csv"))),
                    "variant " + i + " on " + row.get(engine));
            for (List<String> r : csv(dir.resolve("alone" + i + "/results.csv"))) {
                assertEquals(row.get(engine), r.get(r.size() - 1), r.toString());
                int col = header.indexOf(r.get(1));
                assertTrue(col >= 0, r.get(1) + " not in " + header);
                assertEquals(r.get(3), row.get(col), "variant " + i + ", " + r.get(1));
            }
        }
        String report = Files.readString(out.resolve("report.md"));
        assertTrue(report.contains("| target | engine | variants |"), report);
        assertTrue(report.contains("| s | jbullet | 2 |"), report);
        assertTrue(report.contains("| s | bullet3 | 2 |"), report);
        assertTrue(report.contains("`graspsim scenario FILE --engine ENGINE --set"), report);
        assertTrue(Files.size(out.resolve("success-vs-instance_dropper_.position.x.png")) > 1000);
    }

    static List<String> header(Path csv) throws IOException {
        return ResultsCsv.parse(Files.readAllLines(csv).get(0));
    }

    static List<List<String>> csv(Path csv) throws IOException {
        List<String> lines = Files.readAllLines(csv);
        return lines.subList(1, lines.size()).stream().map(ResultsCsv::parse).toList();
    }

    static Map<Integer, List<String>> rows(Path csv) throws IOException {
        Map<Integer, List<String>> out = new TreeMap<>();
        for (List<String> r : csv(csv)) {
            assertEquals(
                    null, out.put(Integer.parseInt(r.get(0)), r), "variant " + r.get(0) + " twice");
        }
        return out;
    }
}
