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
import org.graspsim.sim.Simulator;
import org.graspsim.sim.devices.SimulatedWorld;

/**
 * The speed and memory benchmark ({@code graspsim bench}): steps per second of a world at the
 * thesis's settings (1/500 s, 80 iterations) with free fingers and with contact, the share of
 * time spent outside JBullet's own stepping, the time to read and prepare a 100,000-triangle
 * mesh, and the memory a 10-minute recording at 500 Hz holds. Every figure is the median of
 * several runs after a warm-up.
 */
public final class Benchmark {
    /** One result. */
    public record Metric(String name, double value, String unit, String note) {}

    /** Settings. */
    public record Settings(Path freeWorld, Path contactWorld, int runs, double seconds,
            double recordingSeconds, Path scratch) {}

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
        Speed free = speed(settings.freeWorld());
        out.add(new Metric("steps_per_second_free", free.stepsPerSecond, "1/s",
                settings.freeWorld().toString()));
        Speed contact = speed(settings.contactWorld());
        out.add(new Metric("steps_per_second_contact", contact.stepsPerSecond, "1/s",
                settings.contactWorld() + ", " + contact.contacts + " contact points"));
        out.add(new Metric("overhead_fraction", contact.overhead, "1",
                "time outside JBullet's stepSimulation, contact world"));
        out.add(new Metric("bare_steps_per_second_contact", contact.bareStepsPerSecond, "1/s",
                "the same compiled world stepped with bare stepSimulation calls"));
        out.add(new Metric("mesh_100k_load_seconds", meshSeconds(), "s",
                "read + mass properties + convexity + 64-point hull of a 100,000-triangle OFF"));
        out.add(new Metric("grasp_quality_ms",
                org.graspsim.grasp.GraspBenchmark.medianMillis(10, Math.max(5, settings.runs() * 5)),
                "ms", "one L1 grasp evaluation: 20 contacts x 8 friction cone edges, 6-D hull"));
        out.add(new Metric("recording_10min_memory_mb", recordingMemory(), "MB",
                "heap growth while writing " + settings.recordingSeconds() + " s at 500 Hz"));
        return out;
    }

    private record Speed(double stepsPerSecond, double overhead, double bareStepsPerSecond,
            int contacts) {}

    private Speed speed(Path world) {
        int steps = (int) Math.round(settings.seconds() * 500);
        double[] sps = new double[settings.runs()];
        double[] overhead = new double[settings.runs()];
        double[] bare = new double[settings.runs()];
        int contacts = 0;
        for (int warm = -1; warm < settings.runs(); warm++) {
            SimulatedWorld w = thesisSettings(SimulatedWorld.load(world));
            Simulator sim = w.simulator();
            sim.step(0.2); // settle into contact
            long b0 = w.physics().bulletNanos();
            long t0 = System.nanoTime();
            for (int i = 0; i < steps; i++) {
                sim.singleStep();
            }
            long total = System.nanoTime() - t0;
            long bullet = w.physics().bulletNanos() - b0;
            contacts = w.physics().contactCount();
            long t1 = System.nanoTime();
            for (int i = 0; i < steps; i++) {
                w.physics().stepBare(sim.timestep());
            }
            long bareNanos = System.nanoTime() - t1;
            if (warm >= 0) {
                sps[warm] = steps / (total / 1e9);
                overhead[warm] = 1 - (double) bullet / total;
                bare[warm] = steps / (bareNanos / 1e9);
                progress.printf(Locale.ROOT, "  %s run %d: %.0f steps/s, overhead %.3f%n",
                        world.getFileName(), warm + 1, sps[warm], overhead[warm]);
            }
        }
        return new Speed(median(sps), median(overhead), median(bare), contacts);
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
        return medianOf(() -> {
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
        org.graspsim.record.LogReader.RecordedLog one = org.graspsim.record.LogReader.readAll(probe);
        LogStep step = one.steps().get(one.steps().size() - 1);
        LogChannels channels = one.summary().channels();
        long steps = Math.round(settings.recordingSeconds() * 500);
        MemoryMXBean mem = ManagementFactory.getMemoryMXBean();
        // the recording goes to /dev/null where there is one: the figure is the writer's memory,
        // and ten minutes of the full default world are gigabytes on disk
        Path devNull = Path.of("/dev/null");
        Path log = Files.isWritable(devNull) ? devNull : settings.scratch().resolve("recording.xml");
        long before = usedAfterGc(mem);
        long peak = before;
        try (LogWriter writer = LogWriter.create(log, "bench", 0.002, 1, channels, 1)) {
            for (long i = 1; i <= steps; i++) {
                writer.write(new LogStep(i, i * 0.002, step.bodies(), step.sensors(),
                        step.controllers(), step.contacts(), step.targets()));
                if (i % (steps / 10) == 0) {
                    peak = Math.max(peak, usedAfterGc(mem));
                }
            }
        }
        try {
            double perStep = (double) Files.size(probe) / Math.max(1, one.steps().size());
            progress.printf(Locale.ROOT, "  recording: %d steps, about %.0f MB as a file%n", steps,
                    perStep * steps / 1e6);
            if (!log.equals(devNull)) {
                Files.deleteIfExists(log);
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return (peak - before) / 1e6;
    }

    private static long usedAfterGc(MemoryMXBean mem) {
        System.gc();
        return mem.getHeapMemoryUsage().getUsed();
    }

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
