package org.graspsim.app;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.graspsim.core.InputException;
import org.graspsim.experiment.ExperimentSettings;
import org.graspsim.experiment.Outcome;
import org.graspsim.experiment.ScenarioExperiment;
import org.graspsim.scenario.ScenarioReader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code graspsim scenario FILE}: one scripted manipulation, headless, with its report. */
@Command(
        name = "scenario",
        mixinStandardHelpOptions = true,
        description = {
            "Runs one scenario file (docs/scenario-format.md): its phases drive the"
                    + " joint targets of the robots in its world through the Robot interface, then"
                    + " its criteria (lifted, held, turned, squared, restsOn, passedThrough) are measured."
                    + " Writes into DIR the timeline CSV, plots, report.md and results.csv.",
            "On --robot mock the same targets drive a mock robot with the world's joints; the"
                    + " criteria are then not evaluated and the run passes when every scripted"
                    + " joint ends at its last target.",
            "Exit codes: 0 the scenario passes; 1 it fails; 2 bad input (every problem of the"
                    + " file is listed with its line)."
        })
final class ScenarioCommand implements Callable<Integer> {
    @picocli.CommandLine.Mixin private EngineOption engine = new EngineOption();

    @Parameters(index = "0", paramLabel = "FILE", description = "the scenario file")
    private Path file;

    @Option(names = "--quick", description = "use the phases' quick durations")
    private boolean quick;

    @Option(
            names = "--robot",
            paramLabel = "sim|mock",
            defaultValue = "sim",
            description = "where to run (default: ${DEFAULT-VALUE})")
    private String robot;

    @Option(
            names = "--record",
            paramLabel = "LOG",
            description =
                    "record the simulator's steps into LOG (watch it with"
                            + " 'graspsim replay LOG')")
    private Path record;

    @Option(
            names = "--every",
            paramLabel = "N",
            defaultValue = "5",
            description =
                    "with --record: every Nth step (default: ${DEFAULT-VALUE}, 100 Hz at"
                            + " 1/500 s; 1 records every step, about 17 kB a step for the full rig)")
    private int every;

    @Option(
            names = "--out",
            paramLabel = "DIR",
            description = "where to write (default: experiments/scenario-NAME)")
    private Path out;

    @Option(
            names = "--set",
            paramLabel = "PATH=V",
            description =
                    "change the scenario or its world before it runs, as a sweep's"
                            + " variant does (docs/sweep-format.md): PATH=V, PATH+=V or PATH*=V, e.g."
                            + " 'prototype[cube].mass*=1.2', 'instance[cube].position.x+=0.5',"
                            + " 'timestep=0.001'; repeatable, applied in order")
    private java.util.List<String> set = new java.util.ArrayList<>();

    @Spec private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        ScenarioExperiment.Target target =
                switch (robot) {
                    case "sim" -> ScenarioExperiment.Target.SIMULATOR;
                    case "mock" -> ScenarioExperiment.Target.MOCK;
                    default ->
                            throw new InputException("--robot " + robot + ": expected sim or mock");
                };
        if (record != null && target == ScenarioExperiment.Target.MOCK) {
            throw new InputException(
                    "--record needs the simulator (--robot sim); the mock has"
                            + " no bodies to record");
        }
        if (!org.graspsim.core.Bounds.EVERY.contains(every)) {
            throw new InputException(
                    "--every "
                            + every
                            + ": expected a whole number in "
                            + org.graspsim.core.Bounds.EVERY.describe());
        }
        OutputPaths.check(record, "--record");
        String name = ScenarioReader.read(file).name();
        Path dir = out != null ? out : Path.of("experiments", "scenario-" + name);
        if (java.nio.file.Files.exists(dir) && !java.nio.file.Files.isDirectory(dir)) {
            throw new InputException(
                    "--out " + dir + " is a file; expected a folder for the" + " report");
        }
        PrintWriter o = spec.commandLine().getOut();
        org.graspsim.sweep.Changes changes =
                new org.graspsim.sweep.Changes(
                        set.stream().map(org.graspsim.sweep.Change::parse).toList());
        ScenarioExperiment e =
                ScenarioExperiment.file(file, target, Optional.ofNullable(record), every, changes);
        Path parent = file.toAbsolutePath().getParent();
        // without --engine: the world's own <engine> (named in results.csv as the engine used)
        org.graspsim.world.PhysicsEngine used = engine.engine();
        if (used == null) {
            used =
                    org.graspsim.world.xml.WorldReader.read(
                                    changes.scenario(ScenarioReader.read(file)).world())
                            .config()
                            .engine();
        }
        Outcome outcome =
                ExperimentCommand.execute(
                        e, new ExperimentSettings(quick, dir, parent, parent, used), o);
        o.println(
                name
                        + ": "
                        + (outcome == Outcome.PASSED ? "PASS" : "FAIL")
                        + "; report in "
                        + dir.resolve("report.md")
                        + (record != null ? "; log in " + record : ""));
        return outcome == Outcome.PASSED ? Main.OK : Main.INTERNAL_ERROR;
    }
}
