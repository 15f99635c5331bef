package org.graspsim.sweep;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.graspsim.core.InputFileException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Sweep files: the shipped ones expand as documented; broken ones give located errors. */
class SweepReaderTest {
    private static final Path ROOT = Path.of(System.getProperty("graspsim.root", "."));

    @TempDir Path dir;

    @Test
    void graspLiftRobustnessIs50RandomTrialsOfEachScenario() {
        SweepFile s = SweepReader.read(ROOT.resolve("sweeps/grasp-lift-robustness.xml"));
        List<Variant> v = Variants.expand(s, false);
        assertEquals(200, v.size());
        assertEquals(
                Set.of(
                        "grasp-lift-cube",
                        "grasp-lift-block-small",
                        "grasp-lift-block-large",
                        "grasp-lift-long-cylinder"),
                v.stream().map(Variant::label).collect(Collectors.toSet()));
        for (Variant x : v) {
            double dx = x.parameters().get("instance[${object}].position.x+");
            double turn = x.parameters().get("instance[${object}].rotation.y+");
            double mass = x.parameters().get("prototype[${prototype}].mass*");
            assertTrue(
                    Math.abs(dx) <= 1 && Math.abs(turn) <= 10 && mass >= 0.7 && mass <= 1.3,
                    x.toString());
        }
        // the same draws for every object, the object's own names in the changes
        assertEquals(v.get(0).parameters(), v.get(50).parameters());
        assertTrue(
                v.get(50).changes().toString().contains("instance[block-small].position.x+="),
                v.get(50).changes().toString());
        assertTrue(
                v.get(50)
                        .changes()
                        .toString()
                        .contains("prototype[cylinder-block-small]" + ".mass*="));
        assertEquals(
                List.of("lifted ${object}", "${object} moved in the frame of hand/palm"),
                Variants.criteria(s));
        // handed out interleaved, so that a partial sweep covers every object
        assertEquals(
                List.of(1, 51, 101, 151, 2, 52),
                Sweep.interleaved(v).stream().limit(6).map(Variant::index).toList());
        // the same file gives the same variants
        assertEquals(
                v,
                Variants.expand(
                        SweepReader.read(ROOT.resolve("sweeps/grasp-lift-robustness.xml")), false));
    }

    @Test
    void chapter7VariesOneSettingAtATime() {
        SweepFile s = SweepReader.read(ROOT.resolve("sweeps/chapter7.xml"));
        List<Variant> v = Variants.expand(s, false);
        // 10 steps-per-second values and 9 iteration values sharing 500/80, per experiment
        assertEquals(3 * 18, v.size());
        assertTrue(
                v.stream()
                        .allMatch(
                                x ->
                                        x.parameters().get("stepsPerSecond") == 500
                                                || x.parameters().get("iterations") == 80));
        assertEquals(
                List.of(
                        "real_time_factor_free",
                        "real_time_factor_contact",
                        "cpu_share",
                        "ffj3_max_error",
                        "slide_down_still",
                        "startup_jolt_still",
                        "held_still",
                        "slide_down_moving",
                        "held_moving"),
                Variants.criteria(s));
    }

    private InputFileException broken(String xml) throws IOException {
        SweepFixture.write(dir);
        Path f = Files.writeString(dir.resolve("bad.xml"), xml);
        return assertThrows(InputFileException.class, () -> SweepReader.read(f));
    }

    @Test
    void everyProblemIsReportedWithItsLine() throws IOException {
        InputFileException e =
                broken(
                        """
                <sweep>
                  <scenario file="missing.xml"/>
                  <parameter path="prototype[crate].colour"><values>1</values></parameter>
                  <parameter path="instance[${obj}].position.x" op="add"><values>1</values></parameter>
                  <parameter path="iterations"><uniform min="10" max="20"/></parameter>
                </sweep>
                """);
        String m = e.getMessage();
        assertTrue(m.contains("bad.xml:2:") && m.contains("no such file"), m);
        assertTrue(m.contains("bad.xml:3:") && m.contains("is not a parameter"), m);
        assertTrue(m.contains("bad.xml:4:") && m.contains("${obj}"), m);
        assertTrue(m.contains("bad.xml:5:") && m.contains("count"), m);
    }

    @Test
    void schemaErrorsNameTheElement() throws IOException {
        InputFileException e =
                broken(
                        """
                <sweep>
                  <scenario file="s.xml"/>
                  <design type="latin"/>
                  <parameter path="iterations"><values>ten</values></parameter>
                  <parameter path="timestep"><range from="0.001" to="0.01"/></parameter>
                </sweep>
                """);
        String m = e.getMessage();
        assertTrue(m.contains("bad.xml:3:") && m.contains("latin"), m);
        assertTrue(m.contains("bad.xml:4:") && m.contains("ten"), m);
        assertTrue(m.contains("bad.xml:5:") && m.contains("steps"), m);
    }

    @Test
    void aDoctypeIsRefusedAndNoEntityIsRead() throws IOException {
        Path secret = Files.writeString(dir.resolve("secret.txt"), "SECRET");
        InputFileException e =
                broken(
                        """
                <?xml version="1.0"?>
                <!DOCTYPE sweep [<!ENTITY x SYSTEM "%s">]>
                <sweep name="&x;"><scenario file="s.xml"/></sweep>
                """
                                .formatted(secret.toUri()));
        assertTrue(
                e.getMessage().contains("bad.xml:2") && e.getMessage().contains("DOCTYPE"),
                e.getMessage());
        assertTrue(!e.getMessage().contains("SECRET"));
    }

    @Test
    void aChangeThatDoesNotFitTheWorldIsAnInputError() throws IOException {
        Path scenario = SweepFixture.write(dir);
        SweepFixture.Run r =
                SweepFixture.main(
                        "scenario",
                        scenario.toString(),
                        "--set",
                        "prototype[ghost].mass=3",
                        "--set",
                        "instance[crate].rotation.y=5",
                        "--out",
                        dir.resolve("o").toString());
        assertEquals(2, r.code(), r.err());
        assertTrue(r.err().contains("extra rotation"), r.err());
        r =
                SweepFixture.main(
                        "scenario",
                        scenario.toString(),
                        "--set",
                        "prototype[ghost].mass=3",
                        "--set",
                        "prototype[ground].mass*=2",
                        "--out",
                        dir.resolve("o").toString());
        assertEquals(2, r.code(), r.err());
        assertTrue(
                r.err().contains("has no prototype 'ghost'") && r.err().contains("static body"),
                r.err());
    }
}
