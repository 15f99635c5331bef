package org.graspsim.scenario;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.graspsim.scenario.CheckResult.Status;
import org.graspsim.sweep.Change;
import org.graspsim.sweep.Changes;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * What the push of thesis 7.3.4 needs (issue 15): {@code scenarios/through-hole-easy.xml} with the
 * cube turned 30 degrees about the vertical on the block, measured with {@code <squared>}. The
 * fingertip's push still takes it through the 5 cm hole, so a cube that starts turned about the
 * vertical does not by itself make an in-hand turn necessary.
 */
class ThroughHolePushTest {
    @TempDir Path dir;

    @Test
    void theFingertipPushTakesACubeTurned30DegreesThroughTheHole() throws IOException {
        Path repo = Path.of("").toAbsolutePath();
        String text =
                Files.readString(repo.resolve("scenarios/through-hole-easy.xml"))
                        .replace(
                                "world=\"../worlds/through-hole-easy.xml\"",
                                "world=\"" + repo.resolve("worlds/through-hole-easy.xml") + "\"")
                        .replace(
                                "<wait duration=\"0.5\"/>",
                                "<wait duration=\"0.5\"/><mark name=\"settled\"/>")
                        .replace(
                                "<passedThrough",
                                "<squared body=\"cube\" to=\"plate\" max=\"90\" until=\"settled\"/>"
                                        + "<passedThrough");
        Path f = dir.resolve("through-hole-turned.xml");
        Files.writeString(f, text);
        Changes turn = new Changes(List.of(Change.parse("instance[cube].rotation.y+=30")));
        Scenario s = turn.scenario(ScenarioReader.read(f));
        ScenarioResult r;
        try (Rig rig = Rig.simulated(s, turn, Optional.empty(), 5)) {
            r = ScenarioRunner.run(s, rig, true, line -> {});
        }
        List<CheckResult> c = r.checks();
        // settled on the block, it is still turned 30 deg off the hole's axes
        assertEquals(30, c.get(0).value(), 1.0, c.get(0).detail());
        // wider than the hole (4 (cos 30 + sin 30) = 5.5 cm), it is pushed through all the same:
        // its centre crosses the plate's plane inside the hole, near its centre line
        assertEquals(Status.PASS, c.get(1).status(), c.get(1).detail());
        assertTrue(c.get(1).value() < 0.5, "crossed " + c.get(1).value() + " cm off centre");
    }
}
