package org.graspsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.graspsim.core.InputException;
import org.graspsim.core.math.Vec3;
import org.graspsim.grasp.GraspAnalysis;
import org.graspsim.grasp.GraspProbe;
import org.graspsim.grasp.GraspQuality;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.world.PhysicsEngine;

/**
 * {@code grasp-quality}: does the static grasp score predict the dynamic outcome? In the world of
 * thesis fig. 7.7 ({@code grasp-fig7.7.xml}, the grasp-slip world: a four-finger precision grasp
 * holding a block in the air from the start), the block's mass and its start position along its
 * long axis (the grasp pose on the object) are perturbed; for each variant the L1 epsilon (8 cone
 * edges) is taken once the grasp has settled ({@value #SETTLE} s, the moment the hold begins) and
 * compared with how far the block then slides in the palm's frame, and whether it stays in the
 * hand. Then the 7.3 grasp-lift scenarios, with the object's mass and the grasp pose perturbed:
 * epsilon at the moment of the lift against the slip and drop that follow ({@link
 * GraspLiftQuality}).
 */
public final class GraspQualityExperiment implements Experiment {
    /** s after the start at which the grasp is scored */
    static final double SETTLE = 0.3;

    @Override
    public String name() {
        return "grasp-quality";
    }

    @Override
    public String title() {
        return "Static grasp quality (Ferrari-Canny epsilon) against slip and drop in the dynamic"
                + " simulation (grasp of thesis fig. 7.7 and the 7.3 grasp-lift scenarios)";
    }

    @Override
    public void run(ExperimentRun run) {
        Path world = run.world(GraspSlipExperiment.WORLD);
        if (!Files.isRegularFile(world)) {
            run.notRun("epsilon_vs_slide", "", "", Double.NaN, "", world + " does not exist");
            return;
        }
        double hold = run.quick() ? 1.0 : 4.0;
        List<Double> masses =
                run.quick() ? List.of(40.0, 160.0) : List.of(20.0, 40.0, 80.0, 160.0, 320.0);
        List<Double> offsets = run.quick() ? List.of(0.0) : List.of(-0.6, 0.0, 0.6);
        run.note(
                String.format(
                        Locale.ROOT,
                        "World `%s` with the block's mass (g) and its start"
                                + " position along its long axis (x, cm) perturbed. Epsilon L1 (8 edges, torque"
                                + " over the block's largest radius) at %.1f s; then the slide of the block in"
                                + " the palm's frame over %.1f s and whether it still touches the hand.",
                        GraspSlipExperiment.WORLD,
                        SETTLE,
                        hold));
        String text;
        try {
            text = Files.readString(world);
        } catch (IOException e) {
            throw new InputException("cannot read " + world + ": " + e.getMessage(), e);
        }
        Path models = world.toAbsolutePath().getParent().resolveSibling("models");
        List<double[]> rows = new ArrayList<>();
        for (double mass : masses) {
            for (double dx : offsets) {
                Path variant = variant(text, models, mass, dx);
                double[] r = trial(variant, hold, run.engine());
                run.progress(
                        "mass %.0f g, dx %.1f cm: epsilon %.4f, slide %.3f cm%s",
                        mass, dx, r[0], r[2], r[3] == 1 ? "" : " (dropped)");
                run.measured(
                        "epsilon_L1",
                        String.format(Locale.ROOT, "%.0f g, dx %.1f cm", mass, dx),
                        r[0],
                        "",
                        Double.NaN);
                run.measured(
                        "slide",
                        String.format(Locale.ROOT, "%.0f g, dx %.1f cm", mass, dx),
                        r[2],
                        "cm",
                        Double.NaN);
                rows.add(new double[] {mass, dx, r[0], r[1], r[2], r[3]});
            }
        }
        run.data(
                "grasp-quality.csv",
                List.of("mass_g", "dx_cm", "epsilon_l1", "force_closure", "slide_cm", "held"),
                rows);
        // joined in the order of epsilon (as the grasp-lift plot): a curve, not the trial order
        List<double[]> byEpsilon =
                rows.stream().sorted(java.util.Comparator.comparingDouble(r -> r[2])).toList();
        double[] eps = byEpsilon.stream().mapToDouble(r -> r[2]).toArray();
        double[] slide = byEpsilon.stream().mapToDouble(r -> r[4]).toArray();
        run.plot(
                "epsilon-vs-slide.png",
                new Plot(
                        "Grasp quality at the hold against the slide",
                        "epsilon L1 at " + SETTLE + " s",
                        "slide in " + hold + " s, cm",
                        List.of(new Series("trials", eps, slide)),
                        true),
                "Each point one perturbed grasp (mass, start position), joined in the order of"
                        + " epsilon");
        run.note(
                String.format(
                        Locale.ROOT,
                        "Rank correlation (Spearman) of epsilon and slide"
                                + " over %d trials: %.2f (negative: higher epsilon, less slide). By its definition"
                                + " epsilon does not see the mass: it scores the contacts' geometry and friction"
                                + " per unit normal force, not the forces the fingers can exert; the mass enters"
                                + " only through the contacts the settled grasp ends up with.",
                        rows.size(),
                        spearman(eps, slide)));
        GraspLiftQuality.run(run);
    }

    private static Path variant(String text, Path models, double mass, double dx) {
        String blockMass = "<size>7 3.5 3.6</size><mass>40</mass>";
        java.util.regex.Matcher at =
                java.util.regex.Pattern.compile(
                                "(<instance name=\"object\" prototype=\"grasp-block\">\\s*<position>)"
                                        + "([-0-9.]+)( [^<]*</position>)")
                        .matcher(text);
        if (!text.contains(blockMass) || !at.find()) {
            throw new InputException(
                    GraspSlipExperiment.WORLD
                            + ": the grasp-quality experiment"
                            + " perturbs the block 'grasp-block' ("
                            + blockMass
                            + ") and the <position>"
                            + " of its instance 'object'; the world no longer has them");
        }
        String shifted =
                text.substring(0, at.start())
                        + at.group(1)
                        + String.format(Locale.ROOT, "%.4f", Double.parseDouble(at.group(2)) + dx)
                        + at.group(3)
                        + text.substring(at.end());
        String t =
                shifted.replace("file=\"../models/", "file=\"" + models.toAbsolutePath() + "/")
                        .replace(
                                blockMass,
                                String.format(
                                        Locale.ROOT,
                                        "<size>7 3.5 3.6</size><mass>%s</mass>",
                                        mass));
        try {
            Path dir = Files.createTempDirectory("grasp-quality");
            dir.toFile().deleteOnExit(); // registered first: deleted after the file
            Path f = dir.resolve("variant.xml");
            Files.writeString(f, t);
            f.toFile().deleteOnExit();
            return f;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * @return epsilon, force closure 1/0, slide cm, held 1/0
     */
    private static double[] trial(Path world, double hold, PhysicsEngine engine) {
        SimulatedWorld w = SimSettings.THESIS.load(world, engine);
        GraspProbe probe = GraspProbe.of(w.physics(), GraspSlip.OBJECT, world.toString());
        PhysicsBody palm =
                w.physics()
                        .body(GraspSlip.PALM)
                        .orElseThrow(
                                () -> new InputException(world + ": no body " + GraspSlip.PALM));
        PhysicsBody object = w.physics().body(GraspSlip.OBJECT).orElseThrow();
        w.simulator().step(SETTLE);
        GraspQuality q =
                new GraspAnalysis(8, false, 1, false)
                        .evaluate(
                                probe.contacts(w.simulator().timestep()),
                                probe.centreOfMass(),
                                probe.characteristicLength());
        Vec3 start = palm.pose().inverse().transform(object.pose().position());
        w.simulator().step(hold);
        Vec3 end = palm.pose().inverse().transform(object.pose().position());
        boolean held =
                w.physics().touching(GraspSlip.OBJECT, Double.POSITIVE_INFINITY).stream()
                        .anyMatch(b -> b.startsWith("hand/") || b.equals("hand"));
        return new double[] {
            q.epsilonL1(), q.forceClosure() ? 1 : 0, end.distance(start), held ? 1 : 0
        };
    }

    /** Spearman's rank correlation (NaN for fewer than 3 points). */
    static double spearman(double[] a, double[] b) {
        if (a.length < 3) {
            return Double.NaN;
        }
        double[] ra = ranks(a);
        double[] rb = ranks(b);
        double ma = 0;
        double mb = 0;
        for (int i = 0; i < a.length; i++) {
            ma += ra[i] / a.length;
            mb += rb[i] / a.length;
        }
        double sab = 0;
        double saa = 0;
        double sbb = 0;
        for (int i = 0; i < a.length; i++) {
            sab += (ra[i] - ma) * (rb[i] - mb);
            saa += (ra[i] - ma) * (ra[i] - ma);
            sbb += (rb[i] - mb) * (rb[i] - mb);
        }
        return sab / Math.sqrt(saa * sbb);
    }

    private static double[] ranks(double[] v) {
        Integer[] idx = new Integer[v.length];
        for (int i = 0; i < v.length; i++) {
            idx[i] = i;
        }
        java.util.Arrays.sort(idx, (x, y) -> Double.compare(v[x], v[y]));
        double[] r = new double[v.length];
        for (int i = 0; i < v.length; ) {
            int j = i;
            while (j + 1 < v.length && v[idx[j + 1]] == v[idx[i]]) {
                j++;
            }
            for (int k = i; k <= j; k++) {
                r[idx[k]] = (i + j) / 2.0;
            }
            i = j + 1;
        }
        return r;
    }
}
