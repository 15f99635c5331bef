package org.graspsim.experiment;

import java.nio.file.Path;
import java.util.Objects;

/**
 * How to run an experiment.
 *
 * @param quick the reduced sweep (for CI) instead of the full one
 * @param out the directory to write into (created if missing)
 * @param worlds the directory of the world files ({@code worlds/} of the project)
 * @param scenarios the directory of the scenario files ({@code scenarios/} of the project)
 */
public record ExperimentSettings(boolean quick, Path out, Path worlds, Path scenarios) {
    /** Validates. */
    public ExperimentSettings {
        Objects.requireNonNull(out, "out");
        Objects.requireNonNull(worlds, "worlds");
        Objects.requireNonNull(scenarios, "scenarios");
    }

    /**
     * Settings with the scenarios beside the worlds ({@code worlds/../scenarios}).
     *
     * @param quick the reduced sweep
     * @param out the output directory
     * @param worlds the world files' directory
     */
    public ExperimentSettings(boolean quick, Path out, Path worlds) {
        this(quick, out, worlds, worlds.toAbsolutePath().normalize().resolveSibling("scenarios"));
    }
}
