package org.graspsim.sweep;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.graspsim.core.InputFileException;
import org.graspsim.world.PhysicsEngine;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The engine as a sweep parameter: {@code <parameter path="engine"><values>jbullet
 * bullet3</values>} is crossed with every design; a bad engine is a located error naming the valid
 * ones.
 */
class SweepEngineTest {
    @TempDir Path dir;

    @BeforeEach
    void files() throws IOException {
        SweepFixture.write(dir);
    }

    private SweepFile read(String body) throws IOException {
        return SweepReader.read(
                Files.writeString(
                        dir.resolve("sw.xml"),
                        "<sweep>\n  <scenario file=\"s.xml\"/>\n" + body + "</sweep>\n"));
    }

    private static List<String> engines(List<Variant> v) {
        return v.stream().map(Variant::engineName).toList();
    }

    @Test
    void gridCrossesTheEngineWithTheOtherParameters() throws IOException {
        SweepFile s =
                read(
                        """
                          <parameter path="engine"><values>jbullet bullet3</values></parameter>
                          <parameter path="iterations"><values>10 20 30</values></parameter>
                        """);
        assertEquals(List.of(PhysicsEngine.JBULLET, PhysicsEngine.BULLET3), s.engines());
        assertEquals(List.of("engine", "iterations"), s.parameterColumns());
        List<Variant> v = Variants.expand(s, true);
        assertEquals(6, v.size());
        assertEquals(
                List.of("jbullet", "jbullet", "jbullet", "bullet3", "bullet3", "bullet3"),
                engines(v));
        assertEquals(v.get(0).changes(), v.get(3).changes());
        assertEquals("iterations=20", v.get(4).changes().toString());
        // handed out interleaved across engines too
        assertEquals(
                List.of(1, 4, 2, 5),
                Sweep.interleaved(v).stream().limit(4).map(Variant::index).toList());
    }

    @Test
    void oneAtATimeAndRandomRunEveryPointOnEachEngine() throws IOException {
        SweepFile one =
                read(
                        """
                          <design type="oneAtATime"/>
                          <parameter path="engine"><values>bullet3 jbullet</values></parameter>
                          <parameter path="iterations" base="20"><values>10 20 30</values></parameter>
                          <parameter path="timestep" base="0.002"><values>0.002 0.004</values></parameter>
                        """);
        List<Variant> v = Variants.expand(one, true);
        // 4 distinct one-at-a-time points (the base once), each on both engines
        assertEquals(8, v.size());
        assertEquals("bullet3", v.get(0).engineName());
        assertEquals("jbullet", v.get(4).engineName());
        for (int i = 0; i < 4; i++) {
            assertEquals(v.get(i).changes(), v.get(i + 4).changes());
        }
        SweepFile random =
                read(
                        """
                          <design type="random" samples="3" seed="7"/>
                          <parameter path="engine"><values>jbullet bullet3</values></parameter>
                          <parameter path="prototype[crate].mass" op="scale"><uniform min="0.5" max="1.5"/></parameter>
                        """);
        List<Variant> r = Variants.expand(random, true);
        assertEquals(6, r.size());
        for (int i = 0; i < 3; i++) {
            assertEquals(r.get(i).parameters(), r.get(i + 3).parameters(), "the same draws");
        }
    }

    @Test
    void aVariantShipsWithItsEngine() throws Exception {
        SweepFile s = read("  <parameter path=\"engine\"><values>bullet3</values></parameter>\n");
        Variant v = Variants.expand(s, true).get(0).relativeTo(dir);
        assertEquals(PhysicsEngine.BULLET3, v.engine());
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        try (java.io.ObjectOutputStream o = new java.io.ObjectOutputStream(bytes)) {
            o.writeObject(v);
        }
        try (java.io.ObjectInputStream in =
                new java.io.ObjectInputStream(
                        new java.io.ByteArrayInputStream(bytes.toByteArray()))) {
            assertEquals(v, in.readObject());
        }
    }

    /** --resume runs what is missing and refuses results run on another engine. */
    @Test
    void resumeChecksEachVariantsEngine() throws IOException {
        String body =
                """
                <sweep>
                  <scenario file="s.xml"/>
                  <parameter path="engine"><values>jbullet bullet3</values></parameter>
                  <parameter path="iterations"><values>20</values></parameter>
                </sweep>
                """;
        Path sweep = Files.writeString(dir.resolve("r.xml"), body);
        String out = dir.resolve("out").toString();
        SweepFixture.Run first =
                SweepFixture.main("sweep", sweep.toString(), "--out", out, "--quick");
        assertEquals(0, first.code(), first.err());
        Path csv = dir.resolve("out/results.csv");
        Map<Integer, List<String>> all = SweepDeterminismTest.rows(csv);
        List<String> lines = Files.readAllLines(csv);
        Files.writeString(
                csv,
                lines.stream()
                        .filter(l -> !l.startsWith("2,"))
                        .map(l -> l + "\n")
                        .reduce("", String::concat));
        SweepFixture.Run resumed =
                SweepFixture.main("sweep", sweep.toString(), "--out", out, "--quick", "--resume");
        assertEquals(0, resumed.code(), resumed.err());
        assertTrue(resumed.out().contains("2 variants (1 ran now, 1 already"), resumed.out());
        assertEquals(all, withoutWall(SweepDeterminismTest.rows(csv), all));

        Files.writeString(sweep, body.replace("jbullet bullet3", "bullet3 jbullet"));
        SweepFixture.Run swapped =
                SweepFixture.main("sweep", sweep.toString(), "--out", out, "--quick", "--resume");
        assertEquals(2, swapped.code());
        assertTrue(
                swapped.err().contains("variant 1 was run with '--engine jbullet iterations=20'"),
                swapped.err());
    }

    /** The rows with their wall time and worker taken from {@code like} (those differ by run). */
    private static Map<Integer, List<String>> withoutWall(
            Map<Integer, List<String>> rows, Map<Integer, List<String>> like) {
        Map<Integer, List<String>> out = new java.util.TreeMap<>();
        rows.forEach(
                (i, r) -> {
                    List<String> c = new java.util.ArrayList<>(r);
                    int n = c.size();
                    // wall_s, worker are the 5th- and 4th-last cells
                    c.set(n - 5, like.get(i).get(n - 5));
                    c.set(n - 4, like.get(i).get(n - 4));
                    out.put(i, c);
                });
        return out;
    }

    @Test
    void withoutTheEngineParameterVariantsRunOnTheWorldsOwn() throws IOException {
        SweepFile s = read("  <parameter path=\"iterations\"><values>10</values></parameter>\n");
        assertEquals(List.of(), s.engines());
        assertEquals(List.of("iterations"), s.parameterColumns());
        assertNull(Variants.expand(s, true).get(0).engine());
    }

    @Test
    void theShippedEngineSweepIsThreePlacementsOnEachEngine() {
        SweepFile s =
                SweepReader.read(
                        Path.of(System.getProperty("graspsim.root", "."))
                                .resolve("sweeps/grasp-lift-engines.xml"));
        List<Variant> v = Variants.expand(s, false);
        assertEquals(6, v.size());
        assertEquals(
                List.of("jbullet", "jbullet", "jbullet", "bullet3", "bullet3", "bullet3"),
                engines(v));
    }

    /** An experiment point runs on the variant's engine too (here the arm swing, quick). */
    @Test
    void anExperimentPointRunsOnEachEngine() throws IOException {
        Path worlds = Path.of(System.getProperty("graspsim.root", "."), "worlds").toAbsolutePath();
        Path sweep =
                Files.writeString(
                        dir.resolve("e.xml"),
                        """
                        <sweep>
                          <experiment name="arm-swing" worlds="%s"/>
                          <parameter path="engine"><values>jbullet bullet3</values></parameter>
                          <parameter path="stepsPerSecond"><values>100</values></parameter>
                        </sweep>
                        """
                                .formatted(worlds));
        SweepFixture.Run r =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--workers",
                        "2",
                        "--quick",
                        "--out",
                        dir.resolve("out").toString());
        assertEquals(0, r.code(), r.err());
        Path csv = dir.resolve("out/results.csv");
        List<String> h = SweepDeterminismTest.header(csv);
        Map<Integer, List<String>> rows = SweepDeterminismTest.rows(csv);
        assertEquals("jbullet", rows.get(1).get(h.indexOf("engine")));
        assertEquals("bullet3", rows.get(2).get(h.indexOf("engine")));
        double a = Double.parseDouble(rows.get(1).get(h.indexOf("ffj3_max_error")));
        double b = Double.parseDouble(rows.get(2).get(h.indexOf("ffj3_max_error")));
        assertTrue(Double.isFinite(a) && Double.isFinite(b), rows.toString());
        assertNotEquals(a, b, "the two engines give the same FFJ3 error: " + rows);
        String report = Files.readString(dir.resolve("out/report.md"));
        assertTrue(report.contains("| arm-swing | bullet3 | 1 |"), report);
    }

    @Test
    void aBadEngineIsALocatedErrorNamingTheValidOnes() throws IOException {
        InputFileException e =
                assertThrows(
                        InputFileException.class,
                        () ->
                                read(
                                        """
                                          <parameter path="engine"><values>jbullet physx</values></parameter>
                                          <parameter path="iterations"><values>10 jbullet</values></parameter>
                                        """));
        String m = e.getMessage();
        assertTrue(
                m.contains("sw.xml:3:")
                        && m.contains(
                                "<parameter path=\"engine\">: 'physx' is not an engine; valid:"
                                        + " jbullet, bullet3"),
                m);
        assertTrue(m.contains("sw.xml:4:") && m.contains("'jbullet' is not a number"), m);
        InputFileException twice =
                assertThrows(
                        InputFileException.class,
                        () ->
                                read(
                                        """
                                          <parameter path="engine"><values>bullet3</values></parameter>
                                          <parameter path="engine" base="1"><range from="1" to="2" steps="2"/></parameter>
                                        """));
        String t = twice.getMessage();
        assertTrue(t.contains("sw.xml:4:") && t.contains("varied twice (also at line 3)"), t);
        assertTrue(t.contains("takes <values> with engine names (valid: jbullet, bullet3)"), t);
        assertTrue(t.contains("base=\"1\" does not apply to the engine"), t);
    }
}
