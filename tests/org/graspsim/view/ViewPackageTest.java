package org.graspsim.view;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** The viewer sees snapshots and sends commands: it never touches the physics. */
class ViewPackageTest {
    @Test
    void importsNoPhysics() throws IOException {
        Path dir = Path.of(System.getProperty("graspsim.root", "."),
                "src/main/java/org/graspsim/view");
        List<Path> sources;
        try (Stream<Path> s = Files.list(dir)) {
            sources = s.filter(p -> p.toString().endsWith(".java")).toList();
        }
        assertTrue(sources.size() > 5, "found the sources in " + dir);
        for (Path p : sources) {
            String text = Files.readString(p);
            assertFalse(text.contains("org.graspsim.physics") || text.contains("com.bulletphysics")
                    || text.contains("javax.vecmath"), p + " must not use the physics");
        }
    }
}
