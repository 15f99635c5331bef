package org.graspsim.app;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.graspsim.core.InputException;
import org.graspsim.experiment.Benchmark;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code graspsim bench}: speed and memory figures. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = {"Measures steps per second at the thesis's settings (1/500 s, 80"
                + " iterations) with free fingers and with five-finger contact, the share of time"
                + " outside JBullet's stepping, the time to read and prepare a 100,000-triangle"
                + " mesh, and the memory a 10-minute recording at 500 Hz holds.",
            "Each figure is the median of several runs after a warm-up."})
final class BenchCommand implements Callable<Integer> {
    @Option(names = "--free-world", paramLabel = "WORLD.xml", defaultValue = "worlds/default.xml",
            description = "world with the fingers free (default: ${DEFAULT-VALUE})")
    private Path freeWorld;

    @Option(names = "--contact-world", paramLabel = "WORLD.xml",
            defaultValue = "worlds/contact-fig7.2.xml",
            description = "world with five-finger contact (default: ${DEFAULT-VALUE})")
    private Path contactWorld;

    @Option(names = "--runs", defaultValue = "5", description = "runs per figure (median)")
    private int runs;

    @Option(names = "--seconds", defaultValue = "4",
            description = "simulated seconds per speed run (default ${DEFAULT-VALUE})")
    private double seconds;

    @Option(names = "--recording-seconds", paramLabel = "S",
            description = "length of the recording whose memory is measured (default 600)")
    private Double recordingSeconds;

    @Option(names = "--quick", description = "3 runs of 1 s and a 1-minute recording")
    private boolean quick;

    @Option(names = "--out", paramLabel = "DIR", description = "also write DIR/bench.csv")
    private Path out;

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    /** {@code sweep_speedup_2_workers}: 8 equal variants on 1 local worker vs 2. */
    private Benchmark.Metric sweepSpeedup(PrintWriter o) {
        o.println("bench: sweep of " + org.graspsim.sweep.SweepBenchmark.VARIANTS
                + " arm-swing variants on 1 and on 2 workers");
        o.flush();
        Path worlds = freeWorld.toAbsolutePath().getParent();
        if (!Files.isRegularFile(worlds.resolve("default.xml"))) {
            return new Benchmark.Metric("sweep_speedup_2_workers", Double.NaN, "1",
                    "not measured: its arm-swing variants need " + worlds.resolve("default.xml"));
        }
        try {
            double x = org.graspsim.sweep.SweepBenchmark.speedup(worlds, quick);
            return new Benchmark.Metric("sweep_speedup_2_workers", x, "1", String.format(
                    Locale.ROOT, "wall time of %d equal variants, 1 worker / 2 workers (%d"
                            + " cores, load average %.2f)",
                    org.graspsim.sweep.SweepBenchmark.VARIANTS,
                    Runtime.getRuntime().availableProcessors(),
                    java.lang.management.ManagementFactory.getOperatingSystemMXBean()
                            .getSystemLoadAverage()));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        }
    }

    @Override
    public Integer call() throws IOException {
        for (Path w : List.of(freeWorld, contactWorld)) {
            if (!Files.isRegularFile(w)) {
                throw new InputException(w + ": no such world file (see --free-world and"
                        + " --contact-world)");
            }
        }
        if (runs < 1 || !(seconds > 0)) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(),
                    "--runs must be >= 1 and --seconds > 0");
        }
        Path scratch = Files.createTempDirectory("graspsim-bench");
        PrintWriter o = spec.commandLine().getOut();
        Benchmark.Settings s = new Benchmark.Settings(freeWorld, contactWorld,
                quick ? 3 : runs, quick ? 1 : seconds,
                recordingSeconds != null ? recordingSeconds : quick ? 60 : 600, scratch);
        List<Benchmark.Metric> metrics = new java.util.ArrayList<>(new Benchmark(s, o).run());
        metrics.add(sweepSpeedup(o));
        o.printf(Locale.ROOT, "%-32s %14s  %-4s %s%n", "metric", "value", "unit", "what");
        for (Benchmark.Metric m : metrics) {
            o.printf(Locale.ROOT, "%-32s %14.4f  %-4s %s%n", m.name(), m.value(), m.unit(),
                    m.note());
        }
        if (out != null) {
            Files.createDirectories(out);
            StringBuilder csv = new StringBuilder("metric,value,unit\n");
            for (Benchmark.Metric m : metrics) {
                csv.append(m.name()).append(',').append(m.value()).append(',').append(m.unit())
                        .append('\n');
            }
            Files.writeString(out.resolve("bench.csv"), csv.toString());
            o.println("written " + out.resolve("bench.csv"));
        }
        try (var files = Files.list(scratch)) {
            for (Path p : files.toList()) {
                Files.deleteIfExists(p);
            }
        }
        Files.deleteIfExists(scratch);
        return Main.OK;
    }
}
