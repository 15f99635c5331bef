package org.graspsim.sweep;

import java.io.Serializable;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import org.graspsim.world.PhysicsEngine;

/**
 * One variant of a sweep: what it runs and the changes it runs with. It holds no simulator and
 * nothing mutable, so any worker thread or cluster member can run it; run alone, it gives the same
 * result ({@link VariantRunner}).
 *
 * @param index the variant's number, 1-based, in design order
 * @param label the scenario's or experiment's name
 * @param kind scenario or experiment
 * @param file the scenario file or the experiment's worlds directory, relative to the root it is
 *     run against ('/'-separated), or absolute for a local run
 * @param experiment the experiment's name, "" for a scenario
 * @param repetition which repetition, 1-based
 * @param changes the concrete changes (paths with their {@code ${NAME}} filled in)
 * @param parameters the varied parameters' values by results.csv column
 * @param quick whether the quick durations apply
 * @param vars the target's {@code ${NAME}} values (criteria are named with them)
 * @param engine the physics engine the variant runs on, null for its world's own (the sweep does
 *     not vary the engine)
 */
public record Variant(
        int index,
        String label,
        SweepFile.Kind kind,
        String file,
        String experiment,
        int repetition,
        Changes changes,
        Map<String, Double> parameters,
        boolean quick,
        Map<String, String> vars,
        PhysicsEngine engine)
        implements Serializable {
    private static final long serialVersionUID = 1L;

    /** Copies the map (keeping its order). */
    public Variant {
        Objects.requireNonNull(label, "label");
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(changes, "changes");
        parameters = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(parameters));
        vars = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(vars));
    }

    /**
     * The engine's name for results.csv.
     *
     * @return e.g. "bullet3", or "" for the world's own
     */
    public String engineName() {
        return engine == null ? "" : engine.xmlName();
    }

    /**
     * The file against a root directory.
     *
     * @param root where relative files are
     * @return the scenario file or the worlds directory
     */
    public Path path(Path root) {
        return root.resolve(file);
    }

    /**
     * This variant with its file relative to a root (to ship it to another machine).
     *
     * @param root a directory above the file
     * @return the copy
     */
    public Variant relativeTo(Path root) {
        String rel = root.relativize(Path.of(file)).toString().replace('\\', '/');
        return new Variant(
                index,
                label,
                kind,
                rel,
                experiment,
                repetition,
                changes,
                parameters,
                quick,
                vars,
                engine);
    }
}
