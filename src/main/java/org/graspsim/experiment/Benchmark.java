package org.graspsim.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryMXBean;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.DoubleSupplier;
import org.graspsim.mesh.ConvexHull;
import org.graspsim.mesh.Convexity;
import org.graspsim.mesh.MassProperties;
import org.graspsim.mesh.MeshFiles;
import org.graspsim.mesh.MeshLoad;
import org.graspsim.mesh.SampleMeshes;
import org.graspsim.mesh.TriangleMesh;
import org.graspsim.record.LogChannels;
import org.graspsim.record.LogStep;
import org.graspsim.record.LogWriter;
import org.graspsim.record.Recorder;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.sim.Simulator;
import org.graspsim.world.PhysicsEngine;

/**
 * The speed and memory benchmark ({@code graspsim bench}): per physics engine, the real-time factor
 * of the free world at its own settings, steps per second of a world at the thesis's settings
 * (1/500 s, 80 iterations) with free fingers and with contact, and the share of time spent outside
 * the engine's own stepping (measured through the seam: {@link
 * org.graspsim.physics.PhysicsWorld#engineNanos}); once, the time to read and prepare a
 * 100,000-triangle mesh, and the memory a 10-minute recording at 500 Hz holds. Every figure is the
 * median of several runs after a warm-up; the engines run back to back in one JVM, so their ratios
 * cancel most of the machine's noise.
 */
public final class Benchmark {
    /**
     * Grasp evaluations before the timed ones: about a second of work, after which the JIT has
     * compiled the hull code (measured: 0.90 ms per evaluation after 50, 0.73 after 500, 0.31 after
     * 2000 and 5000), as a quality sensor that runs every step is after its first second.
     */
    static final int GRASP_WARMUP = 3000;

    /**
     * One result.
     *
     * @param name the metric
     * @param engine the engine it was measured on, or null when it does not depend on one
     * @param value the figure
     * @param unit its unit
     * @param note what was measured
     */
    public record Metric(
            String name, PhysicsEngine engine, double value, String unit, String note) {}

    /**
     * Settings.
     *
     * @param freeWorld world with free fingers
     * @param contactWorld world with contact
     * @param runs runs per figure
     * @param seconds simulated seconds per speed run
     * @param recordingSeconds the recording's length, s
     * @param scratch a scratch directory
     * @param engines the engines to measure, in order
     */
    public record Settings(
            Path freeWorld,
            Path contactWorld,
            int runs,
            double seconds,
            double recordingSeconds,
            Path scratch,
            List<PhysicsEngine> engines) {
        /** Copies the list. */
        public Settings {
            engines = List.copyOf(engines);
        }
    }

    private final Settings settings;
    private final java.io.PrintWriter progress;

    /**
     * Creates a benchmark.
     *
     * @param settings what to run
     * @param progress where to print progress
     */
    public Benchmark(Settings settings, java.io.PrintWriter progress) {
        this.settings = settings;
        this.progress = progress;
    }

    /**
     * Runs every measurement.
     *
     * @return the metrics, in a fixed order
     */
    public List<Metric> run() {
        List<Metric> out = new ArrayList<>();
        for (PhysicsEngine e : settings.engines()) {
            progress.println("engine " + e + ":");
            Speed own = speed(settings.freeWorld(), e, false, false);
            out.add(
                    new Metric(
                            "realtime_factor_own_settings",
                            e,
                            own.realTimeFactor,
                            "x",
                            settings.freeWorld()
                                    + " at its own timestep and iterations, overhead "
                                    + String.format(Locale.ROOT, "%.3f", own.overhead)));
            Speed free = speed(settings.freeWorld(), e, true, true);
            out.add(
                    new Metric(
                            "steps_per_second_free",
                            e,
                            free.stepsPerSecond,
                            "1/s",
                            settings.freeWorld()
                                    + (free.fingersMoved
                                            ? ", FFJ3-LFJ3 moving (30 + 30" + " sin(pi t) deg), "
                                            : ", no hand fingers to move, ")
                                    + free.contacts.hand()
                                    + " hand contact points, "
                                    + free.contacts.other()
                                    + " others"));
            Speed contact = speed(settings.contactWorld(), e, true, false);
            out.add(
                    new Metric(
                            "steps_per_second_contact",
                            e,
                            contact.stepsPerSecond,
                            "1/s",
                            settings.contactWorld()
                                    + ", "
                                    + contact.contacts.hand()
                                    + " hand contact points, "
                                    + contact.contacts.other()
                                    + " others"));
            out.add(
                    new Metric(
                            "overhead_fraction",
                            e,
                            contact.overhead,
                            "1",
                            "time outside the engine's own stepping, contact world"));
            out.add(
                    new Metric(
                            "bare_steps_per_second_contact",
                            e,
                            contact.bareStepsPerSecond,
                            "1/s",
                            "the same compiled world stepped by the engine alone"));
        }
        out.add(
                new Metric(
                        "mesh_100k_load_seconds",
                        null,
                        meshSeconds(),
                        "s",
                        "read + mass properties + convexity + 64-point hull of a 100,000-triangle OFF"));
        out.add(
                new Metric(
                        "grasp_quality_ms",
                        null,
                        org.graspsim.grasp.GraspBenchmark.medianMillis(
                                GRASP_WARMUP, Math.max(50, settings.runs() * 50)),
                        "ms",
                        "one L1 grasp evaluation (force closure, epsilon, weakest wrench; no volume):"
                                + " 20 contacts x 8 friction cone edges; thread CPU time after "
                                + GRASP_WARMUP
                                + " warm-up evaluations and batches of 500 until one is no faster"));
        out.add(
                new Metric(
                        "recording_10min_memory_mb",
                        null,
                        recordingMemory(),
                        "MB",
                        "heap growth while writing "
                                + settings.recordingSeconds()
                                + " s at 500 Hz"));
        out.add(
                new Metric(
                        "ik_solve_ms",
                        null,
                        ikSolveMs(),
                        "ms",
                        "closed-form PA10 IK of hand/palm, all branches checked by FK; thread CPU time"));
        return out;
    }

    /** One world's speed; {@code timestep} in s. */
    private record Speed(
            double stepsPerSecond,
            double overhead,
            double bareStepsPerSecond,
            ContactSplit contacts,
            double realTimeFactor,
            boolean fingersMoved) {}

    /**
     * Steps a world at the thesis's settings (or its own); with {@code moveFingers}, the fingers
     * move as in the speed experiment's free half ({@link FingerMotion}).
     */
    private Speed speed(Path world, PhysicsEngine engine, boolean thesis, boolean moveFingers) {
        double[] sps = new double[settings.runs()];
        double[] overhead = new double[settings.runs()];
        double[] bare = new double[settings.runs()];
        double timestep = 0;
        ContactSplit contacts = new ContactSplit(0, 0);
        boolean moved = false;
        for (int warm = -1; warm < settings.runs(); warm++) {
            SimulatedWorld w = SimulatedWorld.load(world, engine);
            if (thesis) {
                thesisSettings(w);
            }
            Simulator sim = w.simulator();
            timestep = sim.timestep();
            int steps = (int) Math.round(settings.seconds() / timestep);
            java.util.Optional<org.graspsim.robot.sim.SimulatedRobot> hand =
                    moveFingers && FingerMotion.canMove(w)
                            ? java.util.Optional.of(
                                    org.graspsim.robot.sim.SimulatedRobot.attach(w, "hand"))
                            : java.util.Optional.empty();
            moved = hand.isPresent();
            java.util.Optional<FingerMotion> fingers = hand.map(FingerMotion::new);
            sim.step(0.2); // settle into contact
            long b0 = w.physics().engineNanos();
            long t0 = System.nanoTime();
            for (int i = 0; i < steps; i++) {
                double t = sim.time();
                fingers.ifPresent(f -> f.apply(t));
                sim.singleStep();
            }
            long total = System.nanoTime() - t0;
            long bullet = w.physics().engineNanos() - b0;
            contacts = ContactSplit.of(w.physics(), "hand");
            hand.ifPresent(org.graspsim.robot.sim.SimulatedRobot::close);
            long t1 = System.nanoTime();
            for (int i = 0; i < steps; i++) {
                w.physics().stepEngineOnly(sim.timestep());
            }
            long bareNanos = System.nanoTime() - t1;
            if (warm >= 0) {
                sps[warm] = steps / (total / 1e9);
                overhead[warm] = 1 - (double) bullet / total;
                bare[warm] = steps / (bareNanos / 1e9);
                progress.printf(
                        Locale.ROOT,
                        "  %s%s run %d: %.0f steps/s, overhead %.3f%n",
                        world.getFileName(),
                        thesis ? "" : " (own settings)",
                        warm + 1,
                        sps[warm],
                        overhead[warm]);
            }
        }
        return new Speed(
                median(sps),
                median(overhead),
                median(bare),
                contacts,
                median(sps) * timestep,
                moved);
    }

    private static SimulatedWorld thesisSettings(SimulatedWorld w) {
        w.simulator().setTimestep(1.0 / 500);
        w.simulator().setIterations(80);
        return w;
    }

    private double meshSeconds() {
        Path off = settings.scratch().resolve("sphere-100k.off");
        TriangleMesh sphere = SampleMeshes.sphereOfAbout(5, 100_000);
        MeshFiles.writeOff(sphere, off);
        return medianOf(
                () -> {
                    long t0 = System.nanoTime();
                    MeshLoad load = MeshFiles.read(off);
                    MassProperties.of(load.mesh(), 100);
                    Convexity.of(load.mesh());
                    ConvexHull.simplified(load.mesh().usedVertices(), 64);
                    return (System.nanoTime() - t0) / 1e9;
                });
    }

    /**
     * Writes a recording of the free world's real step, repeated for the whole duration, and
     * measures the heap it holds (after GC) at its start and its end.
     */
    private double recordingMemory() {
        SimulatedWorld w = thesisSettings(SimulatedWorld.load(settings.freeWorld()));
        Path probe = settings.scratch().resolve("probe.xml");
        Recorder r = Recorder.start(w, probe, "bench", 1);
        w.simulator().step(0.1);
        r.stop();
        org.graspsim.record.LogReader.RecordedLog one =
                org.graspsim.record.LogReader.readAll(probe);
        LogStep step = one.steps().get(one.steps().size() - 1);
        LogChannels channels = one.summary().channels();
        long steps = Math.round(settings.recordingSeconds() * 500);
        MemoryMXBean mem = ManagementFactory.getMemoryMXBean();
        // the recording goes to /dev/null where there is one: the figure is the writer's memory,
        // and ten minutes of the full default world are gigabytes on disk
        Path devNull = Path.of("/dev/null");
        Path log =
                Files.isWritable(devNull) ? devNull : settings.scratch().resolve("recording.xml");
        long before = usedAfterGc(mem);
        long peak = before;
        try (LogWriter writer = LogWriter.create(log, "bench", 0.002, 1, channels, 1)) {
            for (long i = 1; i <= steps; i++) {
                writer.write(
                        new LogStep(
                                i,
                                i * 0.002,
                                step.bodies(),
                                step.sensors(),
                                step.controllers(),
                                step.contacts(),
                                step.targets()));
                if (i % (steps / 10) == 0) {
                    peak = Math.max(peak, usedAfterGc(mem));
                }
            }
        }
        try {
            double perStep = (double) Files.size(probe) / Math.max(1, one.steps().size());
            progress.printf(
                    Locale.ROOT,
                    "  recording: %d steps, about %.0f MB as a file%n",
                    steps,
                    perStep * steps / 1e6);
            if (!log.equals(devNull)) {
                Files.deleteIfExists(log);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return (peak - before) / 1e6;
    }

    /** NaN (with a note on the progress stream) when the free world has no PA10 with a palm. */
    private double ikSolveMs() {
        var world = org.graspsim.world.WorldLoader.load(settings.freeWorld());
        if (world.body("hand/palm").isEmpty()) {
            progress.println(
                    "  ik_solve_ms: "
                            + settings.freeWorld()
                            + " has no hand/palm on a"
                            + " PA10; not measured");
            return Double.NaN;
        }
        var tree = new org.graspsim.kinematics.KinematicTree(world);
        return medianOf(
                () -> org.graspsim.kinematics.IkTiming.meanSolveMs(tree, "hand/palm", 1000));
    }

    private static long usedAfterGc(MemoryMXBean mem) {
        System.gc();
        return mem.getHeapMemoryUsage().getUsed();
    }

    @SuppressWarnings("ReturnValueIgnored") // the warm-up run's result is discarded on purpose
    private double medianOf(DoubleSupplier run) {
        run.getAsDouble(); // warm-up
        double[] v = new double[settings.runs()];
        for (int i = 0; i < v.length; i++) {
            v[i] = run.getAsDouble();
        }
        return median(v);
    }

    private static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }
}
