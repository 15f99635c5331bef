package org.graspsim.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.graspsim.robot.TestHand;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code graspsim scenario FILE} without {@code --engine} runs on the world's own {@code
 * <config><engine>}, and its results.csv and report.md name the engine actually used; {@code
 * --engine} overrides it.
 */
class ScenarioWorldEngineTest {
    @TempDir Path dir;

    private Path scenario() throws IOException {
        String hand = TestHand.xml();
        String config = "<iterations>30</iterations></config>";
        assertTrue(hand.contains(config), hand);
        Files.writeString(
                dir.resolve("w.xml"),
                hand.replace(
                        config, "<iterations>30</iterations><engine>bullet3</engine></config>"));
        return Files.writeString(
                dir.resolve("bend.xml"),
                """
                <scenario world="w.xml">
                  <robot root="hand"/>
                  <move duration="0.4"><target joint="FFJ0" angle="60"/></move>
                  <expect>
                    <turned body="hand/ff/distal" relativeTo="hand" since="start" min="30"/>
                  </expect>
                </scenario>
                """);
    }

    @Test
    void withoutEngineTheWorldsOwnIsUsedAndNamed() throws IOException {
        Path f = scenario();
        Path out = dir.resolve("own");
        CommandLineTest.Result r =
                CommandLineTest.run("scenario", f.toString(), "--out", out.toString());
        assertEquals(0, r.code(), r.out() + r.err());
        List<String> results = Files.readAllLines(out.resolve("results.csv"));
        assertTrue(results.get(0).endsWith(",engine"), results.get(0));
        assertEquals(2, results.size(), results.toString());
        assertTrue(results.get(1).endsWith(",bullet3"), results.get(1));
        String report = Files.readString(out.resolve("report.md"));
        assertTrue(report.contains("bullet3 engine"), report);

        Path other = dir.resolve("jbullet");
        CommandLineTest.Result j =
                CommandLineTest.run(
                        "scenario", f.toString(), "--engine", "jbullet", "--out", other.toString());
        assertEquals(0, j.code(), j.out() + j.err());
        List<String> jr = Files.readAllLines(other.resolve("results.csv"));
        assertTrue(jr.get(1).endsWith(",jbullet"), jr.get(1));
        assertTrue(Files.readString(other.resolve("report.md")).contains("jbullet engine"));
    }
}
