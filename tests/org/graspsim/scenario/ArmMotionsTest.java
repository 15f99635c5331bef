package org.graspsim.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.graspsim.core.InputFileException;
import org.graspsim.core.math.Vec3;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code <moveTo>} and {@code <moveBy>} on the simulator: the PA10 of models/pa10 with a 10 cm tool
 * on its flange (kinematic, so the arm's motors alone place it). The tool's prototype frame is
 * measured after every physics step.
 */
class ArmMotionsTest {
    @TempDir Path dir;

    @BeforeEach
    void world() throws IOException {
        Path pa10 =
                Path.of(System.getProperty("graspsim.root", "."), "models", "pa10", "pa10.xml")
                        .toAbsolutePath();
        Files.writeString(
                dir.resolve("w.xml"),
                """
                <world>
                  <config><gravity>0 -981 0</gravity><timestep>0.002</timestep>
                    <iterations>10</iterations></config>
                  <include file="%s"/>
                  <prototype name="tool">
                    <geometry type="box"><size>4 10 4</size><mass>300</mass>
                      <position>0 5 0</position></geometry>
                    <baseconnector type="fixed"/>
                  </prototype>
                  <prototype name="post" static="true">
                    <geometry type="box"><size>4 4 4</size></geometry></prototype>
                  <instance name="arm" prototype="pa10"/>
                  <instance name="tool" prototype="tool">
                    <connectTo name="mount" connector="flange">arm</connectTo>
                  </instance>
                  <instance name="post" prototype="post"><position>0 60 60</position></instance>
                </world>
                """
                        .formatted(pa10));
    }

    private Scenario scenario(String phases) throws IOException {
        Path f = dir.resolve("s.xml");
        Files.writeString(
                f,
                "<scenario world=\"w.xml\">\n<robot root=\"arm\"/>\n"
                        + "<settings timestep=\"0.002\" iterations=\"10\"/>\n"
                        + phases
                        + "</scenario>\n");
        return ScenarioReader.read(f);
    }

    @Test
    void twentyCentimetresStayOnTheLine() throws IOException {
        // joint move to the tool pointing down in front (flange at 0 69.7 48) and settle, a
        // moveTo 30 cm above the post's centre, then 20 cm sideways; the palm is measured
        // after every step against the straight line
        Scenario s =
                scenario(
                        """
                <move duration="1">
                  <target joint="E1" angle="90"/>
                  <target joint="H1" angle="90"/>
                </move>
                <wait duration="0.5"/>
                <moveTo body="tool" duration="1.5" position="0 30 -10" frame="post"/>
                <moveBy body="tool" duration="2" position="20 0 0"/>
                <wait duration="0.1"/>
                """);
        try (ToolTrace rig = new ToolTrace(Rig.simulated(s, Optional.empty(), 1))) {
            ScenarioRunner.run(s, rig, false, m -> {});
            assertEquals(2550, rig.positions.size());
            Vec3 start = new Vec3(0, 69.7, 48);
            Vec3 a = new Vec3(0, 90, 50);
            Vec3 b = new Vec3(20, 90, 50);
            assertTrue(
                    rig.positions.get(749).distance(start) < 1e-3,
                    rig.positions.get(749).toString());
            assertTrue(
                    rig.positions.get(1499).distance(a) < 0.01, rig.positions.get(1499).toString());
            assertTrue(
                    rig.positions.get(2549).distance(b) < 1e-3, rig.positions.get(2549).toString());
            double worst = ToolTrace.worstOffLine(rig.positions.subList(1500, 2550), a, b);
            assertTrue(worst < 0.1, "20 cm moveBy: " + worst * 10 + " mm off the line");
            double worst1 = ToolTrace.worstOffLine(rig.positions.subList(750, 1500), start, a);
            assertTrue(worst1 < 0.1, "moveTo: " + worst1 * 10 + " mm off the line");
            // the orientation is held: the tool's +y still points down (within 0.1 deg while
            // the motors follow, 0.001 deg at rest)
            for (int k = 750; k < 2550; k++) {
                Vec3 y = rig.rotations.get(k).rotate(Vec3.Y);
                assertTrue(y.distance(new Vec3(0, -1, 0)) < Math.toRadians(0.1), k + ": " + y);
            }
            assertTrue(
                    rig.rotations.get(2549).rotate(Vec3.Y).distance(new Vec3(0, -1, 0))
                            < Math.toRadians(0.001));
        }
    }

    @Test
    void aPathOutOfReachIsRefusedBeforeTheRun() throws IOException {
        Scenario s =
                scenario(
                        """
                <move duration="0.2">
                  <target joint="E1" angle="90"/>
                  <target joint="H1" angle="90"/>
                </move>
                <moveBy body="tool" duration="2" position="0 0 80"/>
                """);
        try (Rig rig = Rig.simulated(s, Optional.empty(), 1)) {
            InputFileException e =
                    assertThrows(
                            InputFileException.class,
                            () -> ScenarioRunner.run(s, rig, false, m -> {}));
            assertTrue(e.getMessage().contains("s.xml:8:"), e.getMessage());
            assertTrue(
                    e.getMessage()
                            .contains("<moveBy> body=\"tool\": the path leaves the reach" + " at"),
                    e.getMessage());
            assertTrue(e.getMessage().contains("beyond the arm's reach"), e.getMessage());
            assertEquals(0, rig.robots().get(0).time(), 1e-12);
        }
    }

    @Test
    void badAttributesAreLocated() throws IOException {
        InputFileException e =
                assertThrows(
                        InputFileException.class,
                        () ->
                                scenario(
                                        """
                <moveTo body="tool" duration="1" position="0 40"/>
                <moveBy body="tool" duration="1" rotation="0 0 0 30"/>
                <moveBy body="tool" duration="1"/>
                """));
        assertTrue(
                e.getMessage().contains("s.xml:4:")
                        && e.getMessage().contains("position=\"0 40\": expected 3 finite numbers"),
                e.getMessage());
        assertTrue(
                e.getMessage().contains("s.xml:5:") && e.getMessage().contains("the axis is zero"),
                e.getMessage());
        assertTrue(
                e.getMessage().contains("s.xml:6:")
                        && e.getMessage().contains("needs position=\"x y z\""),
                e.getMessage());
    }
}
