package org.graspsim.ui;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** The panel talks to the Robot interface and the runner: it never touches the physics. */
class UiPackageTest {
    @Test
    void importsNoPhysicsAndNoRobotImplementation() throws IOException {
        Path dir = Path.of(System.getProperty("graspsim.root", "."),
                "src/main/java/org/graspsim/ui");
        List<Path> sources;
        try (Stream<Path> s = Files.list(dir)) {
            sources = s.filter(p -> p.toString().endsWith(".java")).toList();
        }
        assertTrue(sources.size() > 5, "found the sources in " + dir);
        for (Path p : sources) {
            String text = Files.readString(p);
            assertFalse(text.contains("org.graspsim.physics") || text.contains("com.bulletphysics")
                    || text.contains("javax.vecmath"), p + " must not use the physics");
            assertFalse(text.contains("org.graspsim.robot.sim") || text.contains(
                    "org.graspsim.robot.mock") || text.contains("org.graspsim.robot.real"),
                    p + " must use the Robot interface only");
        }
    }
}
