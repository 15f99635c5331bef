package org.graspsim.sweep;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.OptionalDouble;
import org.graspsim.core.SourceLocation;

/**
 * {@code sweep_speedup_2_workers} of {@code graspsim bench}: the wall time of a sweep of 8 equal
 * variants (the arm swing of thesis 7.1.2 in the default world, each in its own simulator) on
 * one local worker divided by its wall time on two. After a warm-up run of two variants, so
 * that the first timing does not measure the JIT.
 */
public final class SweepBenchmark {
    /** Variants per timed sweep. */
    public static final int VARIANTS = 8;

    private SweepBenchmark() {}

    /**
     * Measures the speed-up.
     *
     * @param worlds the worlds directory (with default.xml)
     * @param quick variants at 100 steps/s instead of the thesis's 500
     * @return wall time with 1 worker / wall time with 2
     * @throws InterruptedException if interrupted
     */
    public static double speedup(Path worlds, boolean quick) throws InterruptedException {
        List<Variant> warmUp = variants(worlds, quick, 2);
        List<Variant> timed = variants(worlds, quick, VARIANTS);
        run(warmUp, 2);
        double one = run(timed, 1);
        double two = run(timed, 2);
        return one / two;
    }

    private static List<Variant> variants(Path worlds, boolean quick, int n) {
        SweepFile.TargetSpec t = new SweepFile.TargetSpec(SweepFile.Kind.EXPERIMENT,
                worlds.toAbsolutePath().normalize(), "arm-swing", Map.of(),
                SourceLocation.of(worlds));
        SweepFile.ParameterSpec sps = new SweepFile.ParameterSpec("stepsPerSecond",
                Change.Op.SET, new SweepFile.Listed(List.of(quick ? 100.0 : 500.0)),
                OptionalDouble.empty(), SourceLocation.of(worlds));
        SweepFile sweep = new SweepFile(worlds.resolve("bench-sweep.xml"), "bench", "",
                List.of(t), List.of(sps), new SweepFile.Design(SweepFile.Design.Type.GRID, 0, 1,
                        n));
        return Variants.expand(sweep, quick);
    }

    /** Runs the variants on {@code workers} threads; returns the wall time, s. */
    private static double run(List<Variant> variants, int workers) throws InterruptedException {
        List<String> errors = new ArrayList<>();
        long t0 = System.nanoTime();
        try (LocalExecutor e = new LocalExecutor(workers)) {
            e.run(variants, (v, r) -> {
                if (!r.error().isEmpty()) {
                    errors.add(r.error());
                }
            });
        }
        double wall = (System.nanoTime() - t0) / 1e9;
        if (!errors.isEmpty()) {
            throw new IllegalStateException("the benchmark's variants failed: " + errors);
        }
        return wall;
    }
}
