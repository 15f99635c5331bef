package org.graspsim.experiment;

import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.graspsim.scenario.Rig;
import org.graspsim.sim.devices.SimulatedWorld;

/**
 * {@code step-response} (thesis 7.2, figs. 7.10-7.13): the middle finger's J2 is stepped from
 * 30° to 35° and from 10° to 75°, J1 following through the J0 coupling; the angle curves of J1
 * and J2 and the time until J2 is within 2° of the target. The thesis measured about 2 s on
 * the real hand for both steps and a much faster response with a slight overshoot in its
 * simulator (fig. 7.13); the criterion is that graspsim's finger, like the thesis's simulated
 * one, settles faster than the real hand's 2 s.
 */
public final class StepResponseExperiment implements Experiment {
    /** The tolerance band of thesis 7.2, deg. */
    static final double BAND = 2.0;
    /** The real hand's time to within 2°, both steps (thesis 7.2), s. */
    static final double THESIS_REAL_HAND_SECONDS = 2.0;

    private record Step(double from, double to, String figure) {
        String label() {
            return String.format(Locale.ROOT, "MFJ2 %.0f->%.0f deg", from, to);
        }

        String file() {
            return String.format(Locale.ROOT, "step-%.0f-%.0f", from, to);
        }
    }

    private static final List<Step> STEPS = List.of(new Step(30, 35, "figs. 7.11 and 7.13"),
            new Step(10, 75, "fig. 7.10"));

    @Override
    public String name() {
        return "step-response";
    }

    @Override
    public String title() {
        return "Step response of the middle finger's J2 with J1 following (thesis 7.2,"
                + " figs. 7.10-7.13)";
    }

    @Override
    public void run(ExperimentRun run) {
        double settle = run.quick() ? 1.0 : 2.0;
        double record = run.quick() ? 1.5 : 4.0;
        SimulatedWorld world = SimSettings.THESIS.load(run.world("default.xml"),
                run.engine());
        run.note(String.format(Locale.ROOT, "World `default.xml` at %s. Each step: the finger is"
                + " brought to the start angle through MFJ0 (J0 = J1 + J2, split evenly onto the"
                + " J1 and J2 controllers), left %.1f s to settle, then the target is changed and"
                + " %.1f s are recorded (the thesis recorded 4 s). Settling time: from the"
                + " step until J2 stays within %.0f° of the target. Dead time: until J2 has moved"
                + " 0.5° towards it.", SimSettings.THESIS, settle, record, BAND));
        try (Rig rig = Rig.simulated(world, List.of("hand"), Optional.empty(), 1)) {
            for (Step s : STEPS) {
                report(run, s, StepResponse.measure(rig, "MF", s.from(), s.to(), settle,
                        record));
            }
        }
        run.note("Thesis 7.2: on the real hand both steps take about 2 s to within 2°, and the"
                + " small step starts moving much later (static friction, fig. 7.11); J1 stays"
                + " a little more open than J2. In the thesis's simulator (fig. 7.13) the"
                + " response is clearly faster with a slight overshoot caused by gravity. The"
                + " graspsim controllers are P controllers with a velocity limit (finger.xml:"
                + " kp 50, 115 deg/s) on torque-limited motors and model neither the dead time"
                + " nor the muscle pressures (fig. 7.12), as the thesis's simulator did not.");
    }

    private static void report(ExperimentRun run, Step s, StepResponse.Curve c) {
        double settling = c.settlingTime(BAND);
        run.progress("%s: within %.0f deg after %.3f s, overshoot %.2f deg", s.label(), BAND,
                settling, c.overshoot());
        run.check("settling_time_2deg", s.label(), settling, "s", THESIS_REAL_HAND_SECONDS,
                "< 2 s (faster than the real hand, as the thesis's simulator was)",
                settling < THESIS_REAL_HAND_SECONDS);
        run.measured("overshoot", s.label(), c.overshoot(), "deg", Double.NaN);
        run.measured("dead_time_0.5deg", s.label(), c.deadTime(0.5), "s", Double.NaN);
        run.measured("j1_minus_j2_final", s.label(), c.finalJ1MinusJ2(), "deg", Double.NaN);
        run.data(s.file() + ".csv", List.of("time_s", "mfj2_deg", "mfj1_deg", "target_deg"),
                c.rows());
        double[] target = new double[c.time().length];
        java.util.Arrays.fill(target, s.to());
        run.plot(s.file() + ".png", new Plot(s.label() + " (graspsim; thesis "
                + s.figure() + ")", "time since the step, s", "angle, deg",
                List.of(new Series("J2", c.time(), c.j2()), new Series("J1", c.time(), c.j1()),
                        new Series("target", c.time(), target)), false),
                "MFJ2 and MFJ1 after the step " + s.label() + "; compare thesis " + s.figure());
    }
}
