package org.graspsim.record;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.graspsim.physics.PhysicsJoint;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.sim.devices.MuscleActuator;
import org.graspsim.world.PhysicsEngine;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * Issue 19's "everywhere" on both engines: a state snapshot of a world with joint friction (Coulomb
 * and viscous, with and without a dynamic motor) and one with a muscle actuator continues bit for
 * bit; the report writes the muscle parameters. (Contact worlds: on JBullet ContactFrictionTest
 * restores a spinning plate with torsional and rolling friction bit for bit; Bullet 3 snapshots
 * cannot restore the contact cache, WorldStateTest.)
 */
class RealismSnapshotTest {
    @TempDir Path dir;

    private SimulatedWorld load(String xml, PhysicsEngine engine) throws IOException {
        Path f = dir.resolve("w" + System.nanoTime() + ".xml");
        Files.writeString(f, xml);
        return SimulatedWorld.load(f, engine);
    }

    private SimulatedWorld pendulum(String actuator, PhysicsEngine engine) throws IOException {
        return load(
                """
                <world>
                  <config><gravity>0 -981 0</gravity><timestep>0.001</timestep></config>
                  <prototype name="rod">
                    <geometry type="box"><size>1 20 1</size><mass>100</mass><position>0 -10 0</position></geometry>
                    <baseconnector type="hinge"/>
                    %s
                  </prototype>
                  <prototype name="stand" static="true">
                    <geometry type="box"><size>2 2 2</size></geometry>
                    <connector type="hinge" name="axle"><friction coulomb="0.001" viscous="0.0005"/></connector>
                    <instance name="rod" prototype="rod"><connectTo name="J" initial="12"/></instance>
                  </prototype>
                  <instance name="stand" prototype="stand"><position>0 100 0</position></instance>
                </world>
                """
                        .formatted(actuator),
                engine);
    }

    private SimulatedWorld finger(PhysicsEngine engine) throws IOException {
        return load(
                """
                <world>
                  <config><gravity>0 -981 0</gravity><timestep>0.002</timestep><iterations>40</iterations></config>
                  <prototype name="link">
                    <geometry type="box"><size>4.5 1 1</size><mass>29</mass><position>2.75 0 0</position></geometry>
                    <baseconnector type="hinge"/>
                    <sensor type="jointangle" name="angle" connector="base"/>
                    <actuator type="muscle" name="muscles" connector="base"><friction>0.01</friction><damping>0.004</damping><supply>4</supply></actuator>
                    <controller type="pid" name="pid" sensor="angle" actuator="muscles"><kp>0.006</kp><tn>0.5</tn><outputlimit>1.5</outputlimit></controller>
                  </prototype>
                  <prototype name="finger" static="true">
                    <geometry type="box"><size>1 1 1</size></geometry>
                    <connector type="hinge" name="c0"><limit>0 90</limit></connector>
                    <instance name="link" prototype="link"><connectTo name="J2" initial="30"/></instance>
                  </prototype>
                  <instance name="hand" prototype="finger"><position>0 20 0</position></instance>
                </world>
                """,
                engine);
    }

    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void aHingeWithJointFrictionContinuesBitIdentically(PhysicsEngine engine) throws IOException {
        for (String actuator :
                List.of(
                        "",
                        "<actuator type=\"dynamicmotor\" name=\"m\""
                                + " connector=\"base\"><maxtorque>0</maxtorque></actuator>")) {
            SimulatedWorld w = pendulum(actuator, engine);
            PhysicsJoint j = w.physics().joints().values().iterator().next();
            w.simulator().step(0.3);
            WorldState s = WorldState.capture(w, "w");
            w.simulator().step(0.5);
            double first = j.angle();
            List<String> inexact = s.restore(w, dir.resolve("snapshot" + actuator.length()));
            assertTrue(inexact.isEmpty(), engine + ": " + inexact);
            w.simulator().step(0.5);
            assertEquals(
                    first, j.angle(), 0, engine + ": the angle, bit for bit (" + actuator + ")");
        }
    }

    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void aMuscleWorldContinuesBitIdentically(PhysicsEngine engine) throws IOException {
        SimulatedWorld w = finger(engine);
        var angle = w.devices().sensor("hand/link/angle").orElseThrow();
        w.devices().controllers().get("hand/link/pid").controller().setSetpoint(35);
        w.simulator().step(0.5);
        WorldState s = WorldState.capture(w, "w");
        w.simulator().step(0.5);
        double first = angle.value();
        MuscleActuator m = (MuscleActuator) w.devices().actuators().get("hand/link/muscles");
        double firstPressure = m.flexorPressureMbar();
        List<String> inexact = s.restore(w, dir.resolve("snapshot"));
        assertTrue(inexact.isEmpty(), engine + ": " + inexact);
        w.simulator().step(0.5);
        assertEquals(first, angle.value(), 0, engine + ": the angle, bit for bit");
        assertEquals(
                firstPressure, m.flexorPressureMbar(), 0, engine + ": the pressure, bit for bit");
    }

    @ParameterizedTest
    @EnumSource(value = PhysicsEngine.class, names = "JBULLET")
    void theReportWritesTheMuscleParameters(PhysicsEngine engine) throws IOException {
        SimulatedWorld w = finger(engine);
        w.simulator().step(0.1);
        Path f = dir.resolve("report.xml");
        StateReport.write(w, "w", f);
        String xml = Files.readString(f);
        assertTrue(xml.contains("<actuator name=\"hand/link/muscles\" type=\"muscle\""), xml);
        assertTrue(xml.contains("supply=\"4.0\""), "the given supply, bar: " + xml);
        assertTrue(xml.contains("radius=\"3.0\""), "the default radius, mm: " + xml);
        assertTrue(xml.contains("friction=\"0.01\""), "N·m: " + xml);
        assertTrue(xml.contains("flexormbar=\""), xml);
    }
}
