package org.graspsim;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The package dependencies point one way (STYLE.md): only {@code physics} touches JBullet and
 * vecmath; the world description knows nothing of physics or the simulator; physics nothing of
 * the simulator; the viewer and the panel nothing of physics, and the panel no Robot
 * implementation.
 */
class ArchitectureTest {
    private static final Path SOURCES = Path.of(System.getProperty("graspsim.root", "."),
            "src", "main", "java", "org", "graspsim");

    /** Files of a package (and its subpackages) importing any of the prefixes. */
    private static List<String> offenders(String pkg, String... prefixes) throws IOException {
        List<String> out = new ArrayList<>();
        try (Stream<Path> files = Files.walk(SOURCES.resolve(pkg))) {
            for (Path f : files.filter(p -> p.toString().endsWith(".java")).toList()) {
                for (String line : Files.readAllLines(f)) {
                    for (String prefix : prefixes) {
                        if (line.startsWith("import " + prefix)) {
                            out.add(SOURCES.relativize(f) + ": " + line);
                        }
                    }
                }
            }
        }
        return out;
    }

    @Test
    void onlyPhysicsUsesJBullet() throws IOException {
        List<String> bad = new ArrayList<>();
        try (Stream<Path> dirs = Files.list(SOURCES)) {
            for (Path d : dirs.filter(Files::isDirectory).toList()) {
                String pkg = d.getFileName().toString();
                if (!pkg.equals("physics")) {
                    bad.addAll(offenders(pkg, "com.bulletphysics", "javax.vecmath"));
                }
            }
        }
        assertEquals(List.of(), bad);
    }

    @Test
    void dependenciesPointOneWay() throws IOException {
        assertEquals(List.of(), offenders("world", "org.graspsim.physics", "org.graspsim.sim",
                "org.graspsim.view", "org.graspsim.ui", "org.graspsim.app"));
        assertEquals(List.of(), offenders("physics", "org.graspsim.sim", "org.graspsim.view",
                "org.graspsim.ui", "org.graspsim.app", "org.graspsim.robot"));
        assertEquals(List.of(), offenders("view", "org.graspsim.physics"));
        // the panel talks to the Robot interface and the runner only
        assertEquals(List.of(), offenders("ui", "org.graspsim.physics", "org.graspsim.robot.sim",
                "org.graspsim.robot.mock", "org.graspsim.robot.real"));
        assertEquals(List.of(), offenders("core", "org.graspsim.world", "org.graspsim.physics",
                "org.graspsim.sim"));
    }
}
