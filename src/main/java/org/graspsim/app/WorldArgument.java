package org.graspsim.app;

import java.nio.file.Files;
import java.nio.file.Path;
import org.graspsim.core.InputException;
import org.graspsim.world.AssembledWorld;
import org.graspsim.world.WorldLoader;

/** Loading the world file a command names, with a clear error when it is not there. */
final class WorldArgument {
    private WorldArgument() {}

    static AssembledWorld load(Path file) {
        if (!Files.isRegularFile(file)) {
            throw new InputException(file + ": no such world file"
                    + (Files.isDirectory(file) ? " (it is a directory)" : ""));
        }
        return WorldLoader.load(file);
    }
}
