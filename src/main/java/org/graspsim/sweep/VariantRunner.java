package org.graspsim.sweep;

import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import org.graspsim.core.GraspsimException;
import org.graspsim.experiment.SettingsTrials;
import org.graspsim.scenario.CheckResult;
import org.graspsim.scenario.Rig;
import org.graspsim.scenario.Scenario;
import org.graspsim.scenario.ScenarioReader;
import org.graspsim.scenario.ScenarioResult;
import org.graspsim.scenario.ScenarioRunner;
import org.graspsim.scenario.Timeline;

/**
 * Runs one variant in a simulator of its own, built for it from the files and thrown away after, on
 * the variant's engine (or its world's own): a scenario exactly as {@code graspsim scenario FILE
 * [--engine E] --set CHANGE...} runs it (same reader, same changes to the parsed world, same rig
 * and runner), so the result is the same on any thread or machine with the same engine; an
 * experiment point through {@link SettingsTrials}.
 */
public final class VariantRunner {
    private VariantRunner() {}

    /**
     * Runs a variant.
     *
     * @param v the variant
     * @param root where its relative file is
     * @param worker the worker's name for the results
     * @return the result; a variant that fails with an error (a diverged simulation, a change that
     *     does not fit the world) is a result with its {@code error}
     */
    public static VariantResult run(Variant v, Path root, String worker) {
        long t0 = System.nanoTime();
        Map<String, Double> criteria = new LinkedHashMap<>();
        boolean passed;
        String sha = "";
        try {
            if (v.kind() == SweepFile.Kind.EXPERIMENT) {
                double dt = v.changes().timestep(1.0 / 500);
                int its = v.changes().iterations(80);
                SettingsTrials.Outcome o =
                        SettingsTrials.run(
                                v.experiment(), v.path(root), dt, its, v.quick(), v.engine());
                o.values().forEach(x -> criteria.put(x.name(), x.value()));
                passed = o.passed();
            } else {
                Scenario s = v.changes().scenario(ScenarioReader.read(v.path(root)));
                ScenarioResult r;
                try (Rig rig = Rig.simulated(s, v.changes(), Optional.empty(), 1, v.engine())) {
                    r = ScenarioRunner.run(s, rig, v.quick(), line -> {});
                }
                for (CheckResult c : r.checks()) {
                    criteria.put(Variants.generic(c.parameter(), v.vars()), c.value());
                }
                passed = r.passed();
                sha = sha256(timelineBytes(r.timeline()));
            }
        } catch (GraspsimException e) {
            return new VariantResult(
                    v.index(),
                    criteria,
                    false,
                    seconds(t0),
                    worker,
                    "",
                    e.getMessage().replaceAll("\\s+", " "));
        }
        return new VariantResult(v.index(), criteria, passed, seconds(t0), worker, sha, "");
    }

    private static double seconds(long t0) {
        return (System.nanoTime() - t0) / 1e9;
    }

    /**
     * The bytes of the timeline CSV that {@code graspsim scenario} writes.
     *
     * @param t the timeline
     * @return the file's bytes
     */
    public static byte[] timelineBytes(Timeline t) {
        return SettingsTrials.csvBytes(t.columns(), t.rows());
    }

    /**
     * SHA-256 in hex.
     *
     * @param bytes the data
     * @return 64 hex digits
     */
    public static String sha256(byte[] bytes) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(bytes));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 is missing from the JDK", e);
        }
    }
}
