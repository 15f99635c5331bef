package org.graspsim.experiment;

import java.nio.file.Path;
import java.util.Objects;

/**
 * How to run an experiment.
 *
 * @param quick the reduced sweep (for CI) instead of the full one
 * @param out the directory to write into (created if missing)
 * @param worlds the directory of the world files ({@code worlds/} of the project)
 */
public record ExperimentSettings(boolean quick, Path out, Path worlds) {
    /** Validates. */
    public ExperimentSettings {
        Objects.requireNonNull(out, "out");
        Objects.requireNonNull(worlds, "worlds");
    }
}
