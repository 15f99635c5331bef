package org.graspsim.experiment;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.graspsim.sim.devices.SimulatedWorld;

/**
 * {@code grasp-slip} (thesis 7.1.3, figs. 7.7-7.9): a four-finger precision grasp of an object
 * that could slide down ({@code grasp-fig7.7.xml}); how far it moves relative to the palm in
 * 6 s with the arm still and with the arm swinging, against the steps per second (80
 * iterations) and the iterations (1/500 s). The thesis gives its values only in figures: below
 * 200 steps/s the object fell out; the slide shrinks up to 500 steps/s and hardly changes
 * beyond; more iterations do not help. Criterion: at the thesis's settings, arm still, the
 * object moves less than 1 cm (thesis 7.3.1: held objects would take minutes to fall out).
 */
public final class GraspSlipExperiment implements Experiment {
    /** The world of fig. 7.7. */
    static final String WORLD = "grasp-fig7.7.xml";
    /** The criterion's bound, cm. */
    static final double HELD = 1.0;

    @Override
    public String name() {
        return "grasp-slip";
    }

    @Override
    public String title() {
        return "Slip of a grasped object against the timestep and the solver iterations (thesis"
                + " 7.1.3, figs. 7.7-7.9)";
    }

    private static List<SimSettings> sweep(boolean quick) {
        List<SimSettings> out = new ArrayList<>();
        List<Integer> sps = quick ? List.of(500) : List.of(100, 200, 300, 500, 700, 1000);
        sps.forEach(n -> out.add(SimSettings.THESIS.withStepsPerSecond(n)));
        List<Integer> its = quick ? List.of() : List.of(10, 20, 40, 120, 160);
        its.forEach(n -> out.add(SimSettings.THESIS.withIterations(n)));
        return out;
    }

    @Override
    public void run(ExperimentRun run) {
        Path world = run.world(WORLD);
        double seconds = run.quick() ? 2.0 : 6.0;
        String criterion = String.format(Locale.ROOT, "< %.0f cm in %.0f s, arm still (held)",
                HELD, seconds);
        if (!Files.isRegularFile(world)) {
            run.notRun("slide_arm_still", SimSettings.THESIS.toString(), "cm", Double.NaN,
                    criterion, world + " does not exist yet");
            run.note("**Not run:** `" + world + "` does not exist yet.");
            return;
        }
        boolean arm = GraspSlip.hasArm(SimulatedWorld.load(world, run.engine()));
        run.note(String.format(Locale.ROOT, "World `%s`: the grasp is the world's own (its"
                + " initial joint positions and held targets); measured is how far the body"
                + " `%s` moves in the frame of `%s` in %.0f s (and the part of it along gravity)."
                + " Arm moving: S2 to −10° at 1 s, +10° at 2.5 s, −10° at 4 s, 0° at 5.5 s."
                + " The thesis's values are in its figures only.", WORLD, GraspSlip.OBJECT,
                GraspSlip.PALM, seconds));
        if (!arm) {
            run.note("The world has no arm joint `arm/S2`: the arm-moving series is not run.");
        }
        List<double[]> rows = new ArrayList<>();
        List<String> fellStill = new ArrayList<>();
        List<String> fellMoving = new ArrayList<>();
        for (SimSettings s : sweep(run.quick())) {
            GraspSlip.Slide still = GraspSlip.run(world, s, seconds, false, run.engine());
            GraspSlip.Slide moving = arm ? GraspSlip.run(world, s, seconds, true, run.engine())
                    : new GraspSlip.Slide(Double.NaN, Double.NaN, true);
            run.progress("%s: slide %.3f cm arm still%s, %.3f cm arm moving%s", s,
                    still.slide(), still.held() ? "" : " (fell out)", moving.slide(),
                    moving.held() ? "" : " (fell out)");
            if (!still.held()) {
                fellStill.add(s.toString());
            }
            if (!moving.held()) {
                fellMoving.add(s.toString());
            }
            if (s.equals(SimSettings.THESIS)) {
                run.check("slide_arm_still", s.toString(), still.slide(), "cm", Double.NaN,
                        criterion, still.slide() < HELD);
            } else {
                run.measured("slide_arm_still", s.toString(), still.slide(), "cm", Double.NaN);
            }
            if (arm) {
                run.measured("slide_arm_moving", s.toString(), moving.slide(), "cm",
                        Double.NaN);
            }
            rows.add(new double[] {s.stepsPerSecond(), s.iterations(), still.slide(),
                still.down(), still.held() ? 1 : 0, moving.slide(), moving.down(),
                arm ? (moving.held() ? 1 : 0) : Double.NaN});
        }
        run.note("Fell out of the hand (no contact with it at the end), arm still: "
                + (fellStill.isEmpty() ? "none" : String.join("; ", fellStill))
                + (arm ? "; arm moving: " + (fellMoving.isEmpty() ? "none"
                        : String.join("; ", fellMoving)) : "") + ". The thesis (7.1.3): below"
                + " 200 steps/s the object fell out; the slide shrinks up to 500 steps/s and"
                + " hardly changes beyond, stays larger for longer with the arm moving; more"
                + " iterations do not help (with the arm moving they made it worse).");
        run.data("slide.csv", List.of("steps_per_second", "iterations", "slide_still_cm",
                "down_still_cm", "held_still", "slide_moving_cm", "down_moving_cm",
                "held_moving"), rows);
        plots(run, rows);
    }

    private static void plots(ExperimentRun run, List<double[]> rows) {
        for (boolean byTimestep : List.of(true, false)) {
            List<double[]> sel = rows.stream().filter(r -> byTimestep ? r[1] == 80
                    : r[0] == 500).toList();
            double[] x = sel.stream().mapToDouble(r -> byTimestep ? r[0] : r[1]).toArray();
            double[] still = sel.stream().mapToDouble(r -> r[2]).toArray();
            double[] moving = sel.stream().mapToDouble(r -> r[5]).toArray();
            String name = byTimestep ? "timestep" : "iterations";
            run.plot("slide-vs-" + name + ".png", new Plot("Slide of the grasped object",
                    byTimestep ? "steps per second, 1/s (80 iterations)"
                            : "solver iterations (500 steps/s)", "slide, cm",
                    List.of(new Series("arm still", x, still),
                            new Series("arm moving", x, moving)), true),
                    "Slide against the " + name + "; compare thesis fig. "
                            + (byTimestep ? "7.8" : "7.9"));
        }
    }
}
