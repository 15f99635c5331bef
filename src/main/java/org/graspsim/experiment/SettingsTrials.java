package org.graspsim.experiment;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.graspsim.core.InputException;
import org.graspsim.robot.Joint;
import org.graspsim.robot.sim.SimulatedRobot;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.world.PhysicsEngine;

/**
 * One point of a chapter 7.1 experiment at given settings, for sweeps ({@code graspsim sweep}): the
 * same procedures as {@code arm-swing} ({@link ArmSwing}), {@code grasp-slip} ({@link GraspSlip})
 * and {@code speed}, each run once in a fresh world at the variant's steps per second and solver
 * iterations, with the experiment's criterion applied to that point.
 */
public final class SettingsTrials {
    /** The experiments a sweep can run. */
    public static final List<String> NAMES = List.of("arm-swing", "grasp-slip", "speed");

    /**
     * One measured value.
     *
     * @param name the column name, e.g. "ffj3_max_error"
     * @param value the value in {@code unit}
     * @param unit e.g. "deg"
     */
    public record Value(String name, double value, String unit) {}

    /**
     * A point's outcome.
     *
     * @param values the measured values, in {@link #columns} order
     * @param passed whether the experiment's criterion holds at this point
     * @param criterion the criterion in words
     */
    public record Outcome(List<Value> values, boolean passed, String criterion) {
        /** Copies the list. */
        public Outcome {
            values = List.copyOf(values);
        }
    }

    private SettingsTrials() {}

    /**
     * The values an experiment's point measures.
     *
     * @param experiment one of {@link #NAMES}
     * @return the column names
     * @throws InputException for another name
     */
    public static List<String> columns(String experiment) {
        return switch (experiment) {
            case "arm-swing" -> List.of("ffj3_max_error");
            case "grasp-slip" ->
                    List.of(
                            "slide_down_still",
                            "startup_jolt_still",
                            "held_still",
                            "slide_down_moving",
                            "held_moving");
            case "speed" ->
                    List.of("real_time_factor_free", "real_time_factor_contact", "cpu_share");
            default ->
                    throw new InputException(
                            "experiment '"
                                    + experiment
                                    + "' cannot run in"
                                    + " a sweep; valid: "
                                    + String.join(", ", NAMES)
                                    + " (the 7.3"
                                    + " manipulations run as <scenario> files)");
        };
    }

    /**
     * Runs one point.
     *
     * @param experiment one of {@link #NAMES}
     * @param worlds the worlds directory
     * @param timestep s; 1/timestep must be a whole number of steps per second
     * @param iterations solver iterations
     * @param quick the experiment's quick durations
     * @param engine the physics engine, null for each world's own
     * @return the outcome
     * @throws InputException for a bad name, setting or world
     */
    public static Outcome run(
            String experiment,
            Path worlds,
            double timestep,
            int iterations,
            boolean quick,
            PhysicsEngine engine) {
        columns(experiment);
        long sps = Math.round(1 / timestep);
        if (sps < 1 || Math.abs(1.0 / sps - timestep) > 1e-12 * timestep) {
            throw new InputException(
                    String.format(
                            Locale.ROOT,
                            "%s: the timestep %s s is not"
                                    + " a whole number of steps per second; the experiments run at 1/N s",
                            experiment,
                            timestep));
        }
        SimSettings s = new SimSettings((int) sps, iterations);
        return switch (experiment) {
            case "arm-swing" -> {
                double e = ArmSwing.run(worlds.resolve("default.xml"), s, engine).maxError();
                yield new Outcome(
                        List.of(new Value("ffj3_max_error", e, "deg")),
                        e <= ArmSwingExperiment.THESIS_AT_500,
                        "ffj3_max_error <= 0.2 deg");
            }
            case "grasp-slip" ->
                    graspSlip(worlds.resolve(GraspSlipExperiment.WORLD), s, quick, engine);
            default -> speed(worlds, s, quick, engine);
        };
    }

    private static Outcome graspSlip(
            Path world, SimSettings s, boolean quick, PhysicsEngine engine) {
        double seconds = quick ? 2.0 : 6.0;
        GraspSlip.Hold still = GraspSlip.run(world, s, seconds, false, engine);
        boolean arm = GraspSlip.hasArm(s.load(world, engine));
        GraspSlip.Hold moving = arm ? GraspSlip.run(world, s, seconds, true, engine) : null;
        return new Outcome(
                List.of(
                        new Value("slide_down_still", still.slideDown(), "cm"),
                        new Value("startup_jolt_still", still.startupJolt(), "cm"),
                        new Value("held_still", still.held() ? 1 : 0, "1"),
                        new Value(
                                "slide_down_moving",
                                moving == null ? Double.NaN : moving.slideDown(),
                                "cm"),
                        new Value(
                                "held_moving",
                                moving == null ? Double.NaN : moving.held() ? 1 : 0,
                                "1")),
                still.held() && (moving == null || moving.held()),
                String.format(
                        Locale.ROOT,
                        "the block held for %.0f s after settling, arm still" + " and moving",
                        seconds));
    }

    /** Steps at the thesis's settings before a speed point is measured (the JIT's warm-up). */
    private static final int WARM_UP_STEPS = 3000;

    private static Outcome speed(Path worlds, SimSettings s, boolean quick, PhysicsEngine engine) {
        double seconds = quick ? 1.0 : 3.0;
        Timing free = realTimeFactor(worlds.resolve("default.xml"), true, s, seconds, engine);
        Path contactWorld = worlds.resolve(SpeedExperiment.CONTACT_WORLD);
        Timing contact =
                Files.isRegularFile(contactWorld)
                        ? realTimeFactor(contactWorld, false, s, seconds, engine)
                        : new Timing(Double.NaN, Double.NaN);
        double share =
                Double.isNaN(contact.cpuShare())
                        ? free.cpuShare()
                        : Math.min(free.cpuShare(), contact.cpuShare());
        return new Outcome(
                List.of(
                        new Value("real_time_factor_free", free.realTimeFactor(), "1"),
                        new Value("real_time_factor_contact", contact.realTimeFactor(), "1"),
                        new Value("cpu_share", share, "1")),
                contact.realTimeFactor() >= SpeedExperiment.REQUIRED,
                "real_time_factor_contact >= 0.7");
    }

    /**
     * A speed point's timing.
     *
     * @param realTimeFactor simulated time / wall time
     * @param cpuShare the simulating thread's CPU time / wall time over the same interval: 1 when
     *     the machine gave the simulation a core the whole time, less when other work took turns on
     *     it (then the real-time factor says less about the simulator than about the load)
     */
    private record Timing(double realTimeFactor, double cpuShare) {}

    /** As {@code speed}: a warm-up at the thesis's settings, then the point's settings. */
    private static Timing realTimeFactor(
            Path world, boolean moving, SimSettings s, double seconds, PhysicsEngine engine) {
        SimulatedWorld w = SimSettings.THESIS.load(world, engine);
        SimulatedRobot hand = SimulatedRobot.attach(w, "hand");
        List<Joint> j3 = new ArrayList<>();
        if (moving) {
            for (String f : List.of("FF", "MF", "RF", "LF")) {
                j3.add(hand.requireJoint(f + "J3"));
            }
        }
        step(w, j3, WARM_UP_STEPS * w.simulator().timestep());
        s.apply(w);
        ThreadMXBean threads = ManagementFactory.getThreadMXBean();
        double t0 = w.simulator().time();
        long c0 = threads.getCurrentThreadCpuTime();
        long n0 = System.nanoTime();
        step(w, j3, seconds);
        double wall = (System.nanoTime() - n0) / 1e9;
        double cpu = (threads.getCurrentThreadCpuTime() - c0) / 1e9;
        double simulated = w.simulator().time() - t0;
        hand.close();
        return new Timing(simulated / wall, c0 < 0 ? Double.NaN : cpu / wall);
    }

    private static void step(SimulatedWorld w, List<Joint> j3, double seconds) {
        int steps = StepResponse.steps(seconds, w.simulator().timestep());
        for (int i = 0; i < steps; i++) {
            double target = 30 + 30 * Math.sin(Math.PI * w.simulator().time());
            for (Joint j : j3) {
                j.target().set(target);
            }
            w.simulator().singleStep();
        }
    }

    /**
     * The bytes {@code results.csv}-style data files are written with, for a timeline: what {@code
     * graspsim scenario} writes as {@code NAME.csv}.
     *
     * @param columns the header
     * @param rows the rows
     * @return the file's bytes (UTF-8, the platform's line separator)
     */
    public static byte[] csvBytes(List<String> columns, List<double[]> rows) {
        StringBuilder b = new StringBuilder();
        String nl = System.lineSeparator();
        b.append(String.join(",", columns.stream().map(Csv::field).toList())).append(nl);
        for (double[] r : rows) {
            for (int i = 0; i < r.length; i++) {
                b.append(i == 0 ? "" : ",").append(Csv.number(r[i]));
            }
            b.append(nl);
        }
        return b.toString().getBytes(java.nio.charset.StandardCharsets.UTF_8);
    }
}
