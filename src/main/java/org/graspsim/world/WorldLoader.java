package org.graspsim.world;

import java.nio.file.Path;
import org.graspsim.core.InputFileException;
import org.graspsim.world.xml.WorldReader;

/** Reads a world file and assembles it: the one entry point from a path to bodies and joints. */
public final class WorldLoader {
    private WorldLoader() {}

    /**
     * Loads a world file.
     *
     * @param file the world file
     * @return the assembled world
     * @throws InputFileException with every problem of the file and the files it names
     */
    public static AssembledWorld load(Path file) {
        return WorldAssembler.assemble(WorldReader.read(file));
    }
}
