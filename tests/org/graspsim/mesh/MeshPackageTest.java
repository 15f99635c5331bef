package org.graspsim.mesh;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** The mesh package stays pure Java: no physics engine types. */
class MeshPackageTest {
    @Test
    void importsNoJBulletOrVecmath() throws IOException {
        Path root = Path.of(System.getProperty("graspsim.root", "."));
        Path dir = root.resolve("src/main/java/org/graspsim/mesh");
        List<Path> sources;
        try (Stream<Path> s = Files.list(dir)) {
            sources = s.filter(p -> p.toString().endsWith(".java")).toList();
        }
        assertTrue(sources.size() > 5, "found the sources in " + dir);
        for (Path p : sources) {
            String text = Files.readString(p);
            assertFalse(text.contains("com.bulletphysics") || text.contains("javax.vecmath"),
                    p + " must not use the physics engine");
        }
    }
}
