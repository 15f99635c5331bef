package org.graspsim.app;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.graspsim.sim.RunnerSettings;
import org.graspsim.sim.SimulationRunner;
import org.graspsim.sim.devices.SimulatedWorld;
import org.graspsim.view.Viewer;
import org.graspsim.view.ViewOptions;
import org.graspsim.world.AssembledWorld;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code graspsim gui WORLD.xml}: the 3D viewer on a world running in real time. */
@Command(name = "gui", mixinStandardHelpOptions = true,
        description = {"Opens the 3D viewer on a world and runs it in real time.",
            "Mouse: left on an object drags it in the image plane, elsewhere orbits; right or"
                + " middle pans; wheel zooms. Keys: W A S D Q E fly, arrows orbit, + - zoom,"
                + " R reset view, TAB switch view, V split screen, F wireframe, C contacts,"
                + " X force arrows, O rendering on/off, SPACE run/pause, N single step,"
                + " T real time on/off, ESC quit.",
            "Exit code 0 when the window is closed, 2 for bad input, when there is no display"
                + " (use 'graspsim run WORLD.xml --duration S' instead), or when the"
                + " simulation diverged."})
final class GuiCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "WORLD.xml", description = "the world file")
    private Path world;

    @Option(names = "--size", paramLabel = "WxH", defaultValue = "1024x768",
            description = "window size (default: 1024x768)")
    private String size;

    @Option(names = "--paused", description = "start paused (SPACE runs)")
    private boolean paused;

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws Exception {
        int[] wh = WindowSize.parse(size, spec.commandLine(), "--size");
        AssembledWorld w = WorldArgument.load(world);
        SimulatedWorld sw = SimulatedWorld.of(w);
        RunnerSettings settings = RunnerSettings.realTimeRunning();
        String name = world.getFileName() == null ? world.toString()
                : world.getFileName().toString();
        try (SimulationRunner runner = SimulationRunner.start(sw.simulator(),
                paused ? settings.paused() : settings);
                Viewer viewer = Viewer.open(w, runner, ViewOptions.DEFAULT, name, wh[0], wh[1],
                        true)) {
            List<AutoCloseable> opened = new ArrayList<>();
            try {
                for (GuiCompanion c : companions()) {
                    opened.add(c.open(runner, name));
                }
                viewer.run();
            } finally {
                for (AutoCloseable c : opened) {
                    c.close();
                }
            }
            if (runner.failure().isPresent()) {
                Throwable f = runner.failure().get();
                if (f instanceof RuntimeException e) {
                    throw e;
                }
                throw new IllegalStateException("the simulation stopped", f);
            }
        }
        return Main.OK;
    }

    /**
     * What opens next to the viewer. The hook for the Swing control panel (org.graspsim.ui),
     * which is not written yet: none so far.
     *
     * @return the companions, in opening order
     */
    static List<GuiCompanion> companions() {
        return List.of();
    }
}
