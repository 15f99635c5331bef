package org.graspsim.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;
import org.graspsim.robot.TestHand;
import org.graspsim.scenario.CheckResult.Status;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The {@code squared} criterion: how far a body's axes are turned off a reference's axes, up to a
 * cube's symmetries; at a mark, at the end, or as its centre crosses the reference's plane.
 */
class SquaredTest {
    @TempDir Path dir;

    private static Quat about(Vec3 axis, double degrees) {
        return Quat.fromAxisAngleDegrees(axis, degrees);
    }

    @Test
    void offSquareIsTheAngleToTheNearestAxisAlignedOrientation() {
        assertEquals(0, Squared.offSquare(Quat.IDENTITY), 1e-6);
        assertEquals(30, Squared.offSquare(about(Vec3.Y, 30)), 1e-6);
        // a cube turned 60 deg is 30 deg from the next face
        assertEquals(30, Squared.offSquare(about(Vec3.Y, 60)), 1e-6);
        assertEquals(0, Squared.offSquare(about(Vec3.Y, 90)), 1e-6);
        assertEquals(0, Squared.offSquare(about(Vec3.X, 180)), 1e-6);
        // a quarter turn about another axis does not change it
        assertEquals(25, Squared.offSquare(about(Vec3.X, 90).times(about(Vec3.Y, -25))), 1e-6);
        // a third of a turn about a body diagonal maps the axes onto each other
        assertEquals(0, Squared.offSquare(about(new Vec3(1, 1, 1), 120)), 1e-6);
        // the largest possible: about 62.8 deg
        assertTrue(Squared.offSquare(about(new Vec3(1, 1, 1), 60)) > 59);
    }

    @Test
    void measuresTheSimulatedBodiesAtAMarkAndAtTheCrossing() throws IOException {
        String extras =
                """
                  <prototype name="ground" static="true">
                    <geometry type="box"><size>120 2 40</size></geometry></prototype>
                  <prototype name="crate">
                    <geometry type="box"><size>4 4 4</size><mass>20</mass></geometry>
                    <friction>0.5</friction></prototype>
                  <prototype name="holed" static="true">
                    <geometry type="box"><size>20 1 7.5</size><position>0 0 6.25</position></geometry>
                    <geometry type="box"><size>20 1 7.5</size><position>0 0 -6.25</position></geometry>
                    <geometry type="box"><size>7.5 1 5</size><position>6.25 0 0</position></geometry>
                    <geometry type="box"><size>7.5 1 5</size><position>-6.25 0 0</position></geometry>
                  </prototype>
                  <instance name="ground" prototype="ground"><position>80 -1 0</position></instance>
                  <instance name="turned" prototype="crate"><position>40 2 0</position>
                    <rotationaxis>0 1 0 -25</rotationaxis></instance>
                  <instance name="sieve" prototype="holed"><position>80 20 0</position></instance>
                  <instance name="dropper" prototype="crate"><position>80 25 0</position>
                    <rotationaxis>0 1 0 10</rotationaxis></instance>
                </world>
                """;
        Files.writeString(dir.resolve("w.xml"), TestHand.xml().replace("</world>", extras));
        Path f = dir.resolve("s.xml");
        Files.writeString(
                f,
                """
                <scenario world="w.xml">
                  <robot root="hand"/>
                  <settings timestep="0.002" iterations="30"/>
                  <wait duration="0.1"/>
                  <mark name="rest"/>
                  <wait duration="0.6"/>
                  <expect>
                    <squared body="turned" to="ground" max="12" until="rest"/>
                    <squared body="turned" to="ground" max="30"/>
                    <squared body="dropper" to="sieve" max="12" crossing="y"/>
                    <squared body="turned" to="sieve" max="12" crossing="y"/>
                  </expect>
                </scenario>
                """);
        Scenario s = ScenarioReader.read(f);
        ScenarioResult r;
        try (Rig rig = Rig.simulated(s, Optional.empty(), 1)) {
            r = ScenarioRunner.run(s, rig, false, line -> {});
        }
        List<CheckResult> c = r.checks();
        // the crate lies on the ground turned 25 deg about the vertical, as placed
        assertEquals(25, c.get(0).value(), 0.5);
        assertEquals(Status.FAIL, c.get(0).status());
        assertEquals(25, c.get(1).value(), 0.5);
        assertEquals(Status.PASS, c.get(1).status());
        // the box dropped through the hole crossed the plate's plane turned 10 deg
        assertEquals(10, c.get(2).value(), 0.5);
        assertEquals(Status.PASS, c.get(2).status(), c.get(2).detail());
        // the crate on the ground never crossed the sieve's plane
        assertTrue(Double.isNaN(c.get(3).value()));
        assertEquals(Status.FAIL, c.get(3).status());
    }
}
