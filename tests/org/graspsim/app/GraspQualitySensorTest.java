package org.graspsim.app;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.graspsim.robot.RobotSensor;
import org.graspsim.robot.TestHand;
import org.graspsim.robot.sim.SimulatedRobot;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.sim.devices.SensorDevice;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The {@code graspquality} sensor: its values in a log and in {@code log csv}, through the Robot
 * interface, and its declaration errors. The world: a 4 cm block on the floor with a 20 g box
 * resting on it (as in GraspCommandTest): 4 contact points pressing down, not force closure.
 */
class GraspQualitySensorTest {
    @TempDir Path dir;

    private static String world(String sensorAttributes) {
        return """
                <world>
                  <config><gravity>0 -981 0</gravity><timestep>0.002</timestep></config>
                  <prototype name="floor" static="true">
                    <geometry type="box"><size>100 2 100</size><position>0 -1 0</position>
                    </geometry>
                  </prototype>
                  <prototype name="block">
                    <geometry type="box"><size>4 4 4</size><mass>50</mass></geometry>
                    <friction>0.5</friction>
                    <sensor type="graspquality" name="quality" %s/>
                  </prototype>
                  <prototype name="weight">
                    <geometry type="box"><size>2 2 2</size><mass>20</mass></geometry>
                    <friction>0.8</friction>
                  </prototype>
                  <instance name="floor" prototype="floor"/>
                  <instance name="object" prototype="block"><position>0 2 0</position></instance>
                  <instance name="weight" prototype="weight"><position>0 5 0</position></instance>
                </world>
                """
                .formatted(sensorAttributes);
    }

    @Test
    void valuesAreRecordedAndExported() throws IOException {
        Path w = dir.resolve("w.xml");
        Files.writeString(w, world("every=\"5\""));
        Path log = dir.resolve("log.xml");
        CommandLineTest.Result r =
                CommandLineTest.run(
                        "run", w.toString(), "--duration", "0.3", "--record", log.toString());
        assertEquals(0, r.code(), r.out() + r.err());
        Path csv = dir.resolve("q.csv");
        CommandLineTest.Result c =
                CommandLineTest.run(
                        "log",
                        "csv",
                        log.toString(),
                        "--channels",
                        "object/quality[*]",
                        "--out",
                        csv.toString());
        assertEquals(0, c.code(), c.out() + c.err());
        List<String> rows = Files.readAllLines(csv);
        assertEquals("time,object/quality[0],object/quality[1],object/quality[2]", rows.get(0));
        assertEquals(151, rows.size(), "header and 150 steps");
        String[] last = rows.get(rows.size() - 1).split(",");
        // not force closure: the contacts only push down, the origin lies about one unit of
        // force outside the wrench space (epsilon is minus that distance, see GraspAnalysisTest)
        double eps = Double.parseDouble(last[1]);
        assertTrue(Math.abs(eps + 1) < 0.1, "epsilon " + eps);
        assertEquals(0, Double.parseDouble(last[2])); // no force closure
        assertTrue(Double.parseDouble(last[3]) >= 3, rows.get(rows.size() - 1));
        // held between evaluations: steps 146..150 (evaluated at step 146) share their values
        for (int k = rows.size() - 4; k < rows.size(); k++) {
            assertEquals(
                    rows.get(rows.size() - 5).substring(rows.get(k - 1).indexOf(',')),
                    rows.get(k).substring(rows.get(k).indexOf(',')));
        }
    }

    /**
     * The held precision grasp of thesis fig. 7.7 (worlds/grasp-fig7.7.xml) with the sensor added
     * to the block's prototype: recorded, read back, replayed and exported, the quality channel
     * shows force closure with a positive epsilon once the fingers, closing from the open start,
     * hold it.
     */
    @Test
    void heldGraspIsRecordedAsForceClosure() throws IOException {
        Path root = Path.of(System.getProperty("graspsim.root", ".")).toAbsolutePath();
        String text =
                Files.readString(root.resolve("worlds/grasp-fig7.7.xml"))
                        .replace("file=\"../models/", "file=\"" + root.resolve("models") + "/")
                        .replaceFirst(
                                "(<prototype name=\"grasp-block\">(?s:.*?))</prototype>",
                                "$1  <sensor type=\"graspquality\" name=\"quality\" every=\"10\"/>\n"
                                        + "  </prototype>");
        assertTrue(text.contains("graspquality"));
        Path w = dir.resolve("fig77.xml");
        Files.writeString(w, text);
        Path log = dir.resolve("fig77.log.xml");
        // the world starts open, the fingers close onto the block on its stand within 1 s
        CommandLineTest.Result r =
                CommandLineTest.run(
                        "run",
                        w.toString(),
                        "--duration",
                        "1.2",
                        "--record",
                        log.toString(),
                        "--every",
                        "10");
        assertEquals(0, r.code(), r.out() + r.err());
        CommandLineTest.Result info = CommandLineTest.run("log", "info", log.toString());
        assertEquals(0, info.code(), info.err());
        assertTrue(info.out().contains("object/quality"), info.out());
        // the log with its quality channel replays: its joint targets go to the robot
        CommandLineTest.Result replay =
                CommandLineTest.run("replay", log.toString(), "--robot", "mock");
        assertEquals(0, replay.code(), replay.out() + replay.err());
        assertTrue(replay.out().matches("(?s).*sent [1-9][0-9]* targets.*"), replay.out());
        Path csv = dir.resolve("fig77.csv");
        CommandLineTest.Result c =
                CommandLineTest.run(
                        "log",
                        "csv",
                        log.toString(),
                        "--channels",
                        "object/quality[0],object/quality[1],object/quality[2]",
                        "--out",
                        csv.toString());
        assertEquals(0, c.code(), c.out() + c.err());
        List<String> rows = Files.readAllLines(csv);
        String[] last = rows.get(rows.size() - 1).split(",");
        assertEquals(1.2, Double.parseDouble(last[0]), 1e-9);
        double eps = Double.parseDouble(last[1]);
        assertTrue(eps > 0.02 && eps < 0.2, rows.get(rows.size() - 1));
        assertEquals(1, Double.parseDouble(last[2]));
        assertTrue(Double.parseDouble(last[3]) >= 4, rows.get(rows.size() - 1));
    }

    @Test
    void robotInterfaceShowsTheValues() {
        String hand = TestHand.xml();
        String extra =
                """
                  <prototype name="block">
                    <geometry type="box"><size>4 4 4</size><mass>50</mass></geometry>
                    <sensor type="graspquality" name="quality" linf="true" volume="true"/>
                  </prototype>
                  <instance name="object" prototype="block"><position>0 30 0</position></instance>
                </world>""";
        Path w = dir.resolve("hand.xml");
        try {
            Files.writeString(w, hand.substring(0, hand.lastIndexOf("</world>")) + extra);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        SimulatedWorld sw = SimulatedWorld.load(w);
        SimulatedRobot robot = SimulatedRobot.attach(sw, "hand");
        List<RobotSensor> q = robot.qualitySensors();
        assertEquals(
                List.of(
                        "object/quality/epsilonL1",
                        "object/quality/forceClosure",
                        "object/quality/contacts",
                        "object/quality/epsilonLinf",
                        "object/quality/volumeL1"),
                q.stream().map(RobotSensor::name).toList());
        sw.simulator().step(0.02);
        SensorDevice live = sw.devices().sensors().get("object/quality");
        double[] fromRobot = q.stream().mapToDouble(RobotSensor::value).toArray();
        assertArrayEquals(live.values(), fromRobot);
        assertEquals(0, fromRobot[2], "the falling block touches nothing yet");
        // the viewer's status line: the sensor's readout in the simulator's snapshot
        org.graspsim.sim.SceneSnapshot snap =
                org.graspsim.sim.SceneSnapshot.capture(
                        sw.simulator(),
                        org.graspsim.sim.SceneSnapshot.Status.IDLE,
                        java.util.Optional.empty());
        assertEquals(List.of("object: no force closure, eps 0.0000 (0 contacts)"), snap.readouts());
        assertTrue(
                org.graspsim.view.Viewer.statusLine(
                                "hand.xml", snap, org.graspsim.view.ViewOptions.DEFAULT)
                        .contains(" | object: no force closure, eps 0.0000 (0 contacts)"));
    }

    @Test
    void badDeclarationsAreReportedWithTheirLocation() throws IOException {
        Path w = dir.resolve("bad.xml");
        Files.writeString(
                w,
                world(
                        "object=\"nosuch\" edges=\"2\" every=\"0\" linf=\"maybe\""
                                + " volume=\"often\""));
        CommandLineTest.Result r = CommandLineTest.run("check", w.toString());
        assertEquals(2, r.code(), r.out() + r.err());
        assertTrue(
                r.err().contains("edges of 'quality' must be an integer 3..64, was '2'"), r.err());
        assertTrue(
                r.err().contains("every of 'quality' must be an integer 1..1000000, was '0'"),
                r.err());
        assertTrue(
                r.err().contains("linf of 'quality' must be true or false, was 'maybe'"), r.err());
        assertTrue(
                r.err().contains("volume of 'quality' must be true or false, was 'often'"),
                r.err());
        assertTrue(r.err().contains("bad.xml:10"), r.err());
        Files.writeString(w, world("object=\"nosuch\""));
        CommandLineTest.Result r2 = CommandLineTest.run("check", w.toString());
        assertEquals(2, r2.code(), r2.out() + r2.err());
        assertTrue(
                r2.err().contains("object of graspquality sensor 'quality': no body 'nosuch'"),
                r2.err());
    }
}
