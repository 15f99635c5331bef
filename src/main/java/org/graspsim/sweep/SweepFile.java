package org.graspsim.sweep;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.OptionalDouble;
import java.util.OptionalInt;
import org.graspsim.core.SourceLocation;
import org.graspsim.world.PhysicsEngine;

/**
 * A sweep file as read ({@code docs/sweep-format.md}): what runs, which parameters vary and how the
 * variants are chosen.
 *
 * @param file the sweep file
 * @param name the sweep's name (the {@code name} attribute, else the file name)
 * @param description what it is for
 * @param targets the scenarios and experiments each variant runs, in file order
 * @param parameters the varied parameters, in file order
 * @param design how the variants are chosen
 * @param engines the engines of a {@code <parameter path="engine">}, in file order; empty: every
 *     variant runs on its world's own engine
 */
public record SweepFile(
        Path file,
        String name,
        String description,
        List<TargetSpec> targets,
        List<ParameterSpec> parameters,
        Design design,
        List<PhysicsEngine> engines) {
    /** The results.csv column of the engine, when the sweep varies it. */
    public static final String ENGINE = "engine";

    /** Copies the lists. */
    public SweepFile {
        Objects.requireNonNull(file, "file");
        targets = List.copyOf(targets);
        parameters = List.copyOf(parameters);
        Objects.requireNonNull(design, "design");
        engines = List.copyOf(engines);
    }

    /**
     * A sweep on its worlds' own engines.
     *
     * @param file the sweep file
     * @param name the sweep's name
     * @param description what it is for
     * @param targets the targets
     * @param parameters the varied parameters
     * @param design how the variants are chosen
     */
    public SweepFile(
            Path file,
            String name,
            String description,
            List<TargetSpec> targets,
            List<ParameterSpec> parameters,
            Design design) {
        this(file, name, description, targets, parameters, design, List.of());
    }

    /**
     * The parameter columns of results.csv: {@code engine} first when the engine varies, then the
     * numeric parameters in file order.
     *
     * @return the column names
     */
    public List<String> parameterColumns() {
        List<String> out = new java.util.ArrayList<>();
        if (!engines.isEmpty()) {
            out.add(ENGINE);
        }
        parameters.forEach(p -> out.add(p.column()));
        return out;
    }

    /**
     * What a variant runs.
     *
     * @param kind a scenario file or a chapter 7.1 experiment
     * @param file the scenario file (absolute), or the experiment's worlds directory (absolute)
     * @param experiment the experiment's name, "" for a scenario
     * @param vars the {@code ${NAME}} values of the parameter paths
     * @param where the element
     */
    public record TargetSpec(
            Kind kind,
            Path file,
            String experiment,
            Map<String, String> vars,
            SourceLocation where) {
        /** Copies the map, keeping its order. */
        public TargetSpec {
            vars = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(vars));
        }

        /**
         * The name in results.csv.
         *
         * @return the scenario's file name without ".xml", or the experiment's name
         */
        public String label() {
            if (kind == Kind.EXPERIMENT) {
                return experiment;
            }
            String n = file.getFileName().toString();
            return n.endsWith(".xml") ? n.substring(0, n.length() - 4) : n;
        }
    }

    /** What kind of run. */
    public enum Kind {
        /** A scenario file. */
        SCENARIO,
        /** One of {@link org.graspsim.experiment.SettingsTrials#NAMES}. */
        EXPERIMENT
    }

    /**
     * A varied parameter.
     *
     * @param path the parameter path, may contain {@code ${NAME}}
     * @param op how its values are applied
     * @param values where its values come from
     * @param base its value while others vary in a one-at-a-time design, if given
     * @param where the element
     */
    public record ParameterSpec(
            String path, Change.Op op, Values values, OptionalDouble base, SourceLocation where) {
        /**
         * The column in results.csv.
         *
         * @return e.g. {@code instance[${object}].position.x+}
         */
        public String column() {
            return Change.column(path, op);
        }
    }

    /** Where a parameter's values come from. */
    public sealed interface Values {
        /**
         * How many values a grid takes, or 0 for a distribution without a count.
         *
         * @return the count
         */
        int count();
    }

    /**
     * Listed values (a {@code <values>} list or an expanded {@code <range>}).
     *
     * @param values the values
     */
    public record Listed(List<Double> values) implements Values {
        /** Copies. */
        public Listed {
            values = List.copyOf(values);
        }

        @Override
        public int count() {
            return values.size();
        }
    }

    /**
     * A uniform distribution.
     *
     * @param min the lower bound
     * @param max the upper bound (&ge; min)
     * @param samples values drawn for a grid, if given
     */
    public record Uniform(double min, double max, OptionalInt samples) implements Values {
        @Override
        public int count() {
            return samples.orElse(0);
        }
    }

    /**
     * A normal distribution.
     *
     * @param mean the mean
     * @param sd the standard deviation (&ge; 0)
     * @param samples values drawn for a grid, if given
     */
    public record Normal(double mean, double sd, OptionalInt samples) implements Values {
        @Override
        public int count() {
            return samples.orElse(0);
        }
    }

    /**
     * How variants are chosen.
     *
     * @param type grid, random or one at a time
     * @param samples variants per target in a random design
     * @param seed the random numbers' seed
     * @param repetitions how often each variant runs
     */
    public record Design(Type type, int samples, long seed, int repetitions) {
        /** The design types. */
        public enum Type {
            /** Every combination of every parameter's values. */
            GRID,
            /** {@code samples} combinations drawn at random. */
            RANDOM,
            /** Each parameter's values in turn, the others at their base values. */
            ONE_AT_A_TIME
        }
    }
}
