package org.graspsim.app;

import org.graspsim.sim.SimulationRunner;

/**
 * Something {@code graspsim gui} opens next to the 3D viewer, such as the control panel of
 * thesis 6.7 (fig. 6.7): it gets the runner, reads its snapshots and sends it commands, and is
 * closed when the viewer window closes. Add implementations to
 * {@link GuiCommand#companions()}.
 */
@FunctionalInterface
interface GuiCompanion {
    /**
     * Opens the companion (on the viewer's thread; start your own, e.g. Swing's, from here).
     *
     * @param runner the running simulation
     * @param worldName the world's name, for titles
     * @return what to close when the viewer closes
     */
    AutoCloseable open(SimulationRunner runner, String worldName);
}
