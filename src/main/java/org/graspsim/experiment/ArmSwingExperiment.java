package org.graspsim.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * {@code arm-swing} (thesis 7.1.2, figs. 7.4-7.6): the maximum deviation of FFJ3 from its
 * target while the arm's S2 swings back and forth ({@link ArmSwing}), against the steps per
 * second (at 80 iterations) and against the solver iterations (at 1/500 s). The thesis reports
 * 4.17° at 100 steps/s and about 0.2° at 500 steps/s; the criterion is graspsim ≤ 0.2° at 500
 * steps/s and 80 iterations.
 */
public final class ArmSwingExperiment implements Experiment {
    /** The thesis's error at 100 steps/s, 80 iterations, deg. */
    static final double THESIS_AT_100 = 4.17;
    /** The thesis's remaining error at 500 steps/s, 80 iterations, deg. */
    static final double THESIS_AT_500 = 0.2;

    @Override
    public String name() {
        return "arm-swing";
    }

    @Override
    public String title() {
        return "Finger joint error while the arm swings (thesis 7.1.2, figs. 7.4-7.6)";
    }

    private static List<Integer> stepsPerSecond(boolean quick) {
        return quick ? List.of(100, 500) : List.of(100, 200, 300, 400, 500, 600, 700, 800, 900,
                1000);
    }

    private static List<Integer> iterations(boolean quick) {
        return quick ? List.of(20, 80) : List.of(10, 20, 40, 60, 80, 100, 120, 140, 160);
    }

    @Override
    public void run(ExperimentRun run) {
        Path world = run.world("default.xml");
        Map<SimSettings, ArmSwing.Trace> traces = new LinkedHashMap<>();
        List<SimSettings> timestepSweep = new ArrayList<>();
        for (int sps : stepsPerSecond(run.quick())) {
            timestepSweep.add(SimSettings.THESIS.withStepsPerSecond(sps));
        }
        List<SimSettings> iterationSweep = new ArrayList<>();
        for (int n : iterations(run.quick())) {
            iterationSweep.add(SimSettings.THESIS.withIterations(n));
        }
        List<SimSettings> all = new ArrayList<>(timestepSweep);
        iterationSweep.stream().filter(s -> !all.contains(s)).forEach(all::add);
        for (SimSettings s : all) {
            ArmSwing.Trace t = ArmSwing.run(world, s, run.engine());
            traces.put(s, t);
            run.progress("%s: max FFJ3 error %.3f deg at %.3f s (%d/%d)", s, t.maxError(),
                    t.maxErrorTime(), traces.size(), all.size());
            record(run, s, t);
        }
        run.note(String.format(Locale.ROOT, "World `default.xml`. Every joint at 0°; at %.1f s"
                + " S2 is commanded to −%.0f°, at %.1f s to +%.0f° (kinematic motor, 57.3°/s,"
                + " 114.6°/s²); %.1f s per run. Measured: the largest |FFJ3 − target| from the"
                + " start of the swing on. Thesis: 4.17° at 100 steps/s, about 0.2° at 500"
                + " steps/s (80 iterations), a rise at 600 steps/s that it traces to when the"
                + " arm starts between two steps (fig. 7.6); no other values are in the"
                + " text.", ArmSwing.FIRST_MOVE, ArmSwing.AMPLITUDE, ArmSwing.SECOND_MOVE,
                ArmSwing.AMPLITUDE, ArmSwing.DURATION));
        sweepFiles(run, "timestep", "steps per second, 1/s", timestepSweep, traces, true,
                "fig. 7.4");
        sweepFiles(run, "iterations", "solver iterations", iterationSweep, traces, false,
                "fig. 7.5");
        timeline(run, traces);
    }

    private static void record(ExperimentRun run, SimSettings s, ArmSwing.Trace t) {
        String setting = s.toString();
        if (s.equals(SimSettings.THESIS)) {
            run.check("ffj3_max_error", setting, t.maxError(), "deg", THESIS_AT_500,
                    "<= 0.2 deg (at least as good as the thesis)", t.maxError() <= THESIS_AT_500);
        } else {
            double thesis = s.equals(SimSettings.THESIS.withStepsPerSecond(100)) ? THESIS_AT_100
                    : Double.NaN;
            run.measured("ffj3_max_error", setting, t.maxError(), "deg", thesis);
        }
    }

    private static void sweepFiles(ExperimentRun run, String name, String axis,
            List<SimSettings> sweep, Map<SimSettings, ArmSwing.Trace> traces,
            boolean byTimestep, String figure) {
        List<double[]> rows = new ArrayList<>();
        double[] x = new double[sweep.size()];
        double[] y = new double[sweep.size()];
        for (int i = 0; i < sweep.size(); i++) {
            SimSettings s = sweep.get(i);
            ArmSwing.Trace t = traces.get(s);
            x[i] = byTimestep ? s.stepsPerSecond() : s.iterations();
            y[i] = t.maxError();
            rows.add(new double[] {s.stepsPerSecond(), s.iterations(), t.maxError(),
                t.maxErrorTime()});
        }
        run.data("error-vs-" + name + ".csv", List.of("steps_per_second", "iterations",
                "ffj3_max_error_deg", "at_time_s"), rows);
        run.plot("error-vs-" + name + ".png", new Plot("Largest FFJ3 error while the arm swings",
                axis, "largest |FFJ3 - target|, deg", List.of(new Series("graspsim", x, y)), true),
                "Largest FFJ3 error against the " + (byTimestep ? "steps per second (80"
                        + " iterations)" : "solver iterations (500 steps/s)")
                        + "; compare thesis " + figure);
    }

    private static void timeline(ExperimentRun run, Map<SimSettings, ArmSwing.Trace> traces) {
        List<SimSettings> shown = new ArrayList<>();
        for (int sps : List.of(500, 600)) {
            SimSettings s = SimSettings.THESIS.withStepsPerSecond(sps);
            if (traces.containsKey(s)) {
                shown.add(s);
            }
        }
        List<Series> series = new ArrayList<>();
        for (SimSettings s : shown) {
            ArmSwing.Trace t = traces.get(s);
            series.add(new Series(s.stepsPerSecond() + " steps/s", t.time(), t.error()));
            List<double[]> rows = new ArrayList<>();
            double[] time = t.time();
            double[] err = t.error();
            for (int i = 0; i < time.length; i++) {
                rows.add(new double[] {time[i], err[i]});
            }
            run.data("error-over-time-" + s.stepsPerSecond() + ".csv",
                    List.of("time_s", "ffj3_error_deg"), rows);
        }
        run.plot("error-over-time.png", new Plot("FFJ3 error over time, 80 iterations",
                "time, s", "|FFJ3 - target|, deg", series, false),
                "FFJ3 error over time at " + String.join(" and ", shown.stream()
                        .map(s -> s.stepsPerSecond() + "").toList())
                        + " steps/s; compare thesis fig. 7.6");
    }
}
