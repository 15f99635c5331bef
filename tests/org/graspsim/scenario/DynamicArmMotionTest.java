package org.graspsim.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.graspsim.core.math.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * moveTo and moveBy drive the PA10 under physics ("pa10-dynamic", Bullet 3): the planned IK targets
 * of every step become the PID set points, and the tool on the flange follows the straight lines of
 * a 10 cm move down and a 20 cm move sideways. The PID lags the moving set point (a velocity loop
 * with kp = 20 1/s trails by about ω/kp), so the bound is looser than the kinematic arm's 1 mm:
 * within 3 mm of each line throughout, and within 1 mm of its end 0.5 s after it (measured: 0.4 and
 * 0.8 mm off the lines, 0.2 and 0.55 mm from the ends). (The tool stays in front: with H1 beyond 90
 * deg this tool touches the forearm, which a dynamic arm feels and a kinematic one does not.)
 */
class DynamicArmMotionTest {
    @TempDir Path dir;

    @Test
    void twentyCentimetresFollowTheLineWithTheDynamicArm() throws IOException {
        Path pa10 =
                Path.of(System.getProperty("graspsim.root", "."), "models", "pa10", "pa10.xml")
                        .toAbsolutePath();
        Files.writeString(
                dir.resolve("w.xml"),
                """
                <world>
                  <config><gravity>0 -981 0</gravity><timestep>0.002</timestep>
                    <iterations>80</iterations><engine>bullet3</engine></config>
                  <include file="%s"/>
                  <prototype name="tool">
                    <geometry type="box"><size>4 10 4</size><mass>300</mass>
                      <position>0 5 0</position></geometry>
                    <baseconnector type="fixed"/>
                  </prototype>
                  <instance name="arm" prototype="pa10-dynamic"/>
                  <instance name="tool" prototype="tool">
                    <connectTo name="mount" connector="flange">arm</connectTo>
                  </instance>
                </world>
                """
                        .formatted(pa10));
        Path f = dir.resolve("s.xml");
        Files.writeString(
                f,
                """
                <scenario world="w.xml">
                <robot root="arm"/>
                <settings timestep="0.002" iterations="80"/>
                <move duration="1">
                  <target joint="S2" angle="20"/>
                  <target joint="E1" angle="70"/>
                  <target joint="H1" angle="90"/>
                </move>
                <wait duration="1"/>
                <moveBy body="tool" duration="1.5" position="0 -10 0"/>
                <wait duration="0.5"/>
                <moveBy body="tool" duration="2" position="20 0 0"/>
                <wait duration="0.5"/>
                </scenario>
                """);
        Scenario s = ScenarioReader.read(f);
        try (ToolTrace rig = new ToolTrace(Rig.simulated(s, Optional.empty(), 1))) {
            ScenarioRunner.run(s, rig, false, m -> {});
            assertEquals(3250, rig.positions.size());
            // the tool pointing down (S2 + E1 + H1 = 180) in front of the arm: FK of the
            // joint targets, settled for 1 s
            Vec3 start = rig.positions.get(999);
            Vec3 a = start.plus(new Vec3(0, -10, 0));
            Vec3 b = a.plus(new Vec3(20, 0, 0));
            double down = ToolTrace.worstOffLine(rig.positions.subList(1000, 1750), start, a);
            double atA = rig.positions.get(1999).distance(a);
            double off = ToolTrace.worstOffLine(rig.positions.subList(2000, 3000), a, b);
            double atB = rig.positions.get(3249).distance(b);
            System.out.printf(
                    "dynamic arm: down %.3f mm off the line, %.3f mm from its end;"
                            + " sideways %.3f mm off the line, %.3f mm from its end%n",
                    down * 10, atA * 10, off * 10, atB * 10);
            assertTrue(down < 0.3, "10 cm down: " + down * 10 + " mm off the line");
            assertTrue(
                    atA < 0.1,
                    "0.5 s after the move down the tool is " + atA * 10 + " mm from its end");
            assertTrue(off < 0.3, "20 cm sideways: " + off * 10 + " mm off the line");
            assertTrue(
                    atB < 0.1,
                    "0.5 s after the sideways move the tool is " + atB * 10 + " mm from its end");
        }
    }
}
