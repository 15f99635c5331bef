package org.graspsim.grasp;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.graspsim.core.math.Vec3;

/**
 * The benchmark's grasp-quality figure: one L1 evaluation (wrenches, rank, force closure, epsilon
 * and weakest wrench; no volume, which needs the full hull) of 20 contacts with 8-edge friction
 * cones on an ellipsoid of half-axes 3, 2, 1.5 cm (fixed seed, normals tilted up to about 17° from
 * the inward direction, μ 0.5).
 */
public final class GraspBenchmark {
    /** the contact count measured */
    public static final int CONTACTS = 20;

    private GraspBenchmark() {}

    /**
     * @return the measured grasp's contacts (fixed seed), centre of mass at the origin, ρ 3 cm
     */
    static List<GraspContact> contacts() {
        Random rnd = new Random(17);
        List<GraspContact> cs = new ArrayList<>();
        for (int i = 0; i < CONTACTS; i++) {
            Vec3 u =
                    new Vec3(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian())
                            .normalized();
            Vec3 tilt =
                    new Vec3(rnd.nextGaussian(), rnd.nextGaussian(), rnd.nextGaussian()).times(0.3);
            cs.add(
                    new GraspContact(
                            "finger",
                            new Vec3(3 * u.x(), 2 * u.y(), 1.5 * u.z()),
                            u.times(-1).plus(tilt).normalized(),
                            0.5,
                            0));
        }
        return cs;
    }

    /** warm-up evaluations per batch once the fixed warm-up is done */
    private static final int BATCH = 500;

    /** at most this many batches beyond the fixed warm-up */
    private static final int MAX_BATCHES = 20;

    /**
     * Times evaluations after a warm-up: {@code warmup} evaluations, then batches of {@value
     * #BATCH} until one is no faster than 0.97 times the fastest before it (at most {@value
     * #MAX_BATCHES}): the JIT compiles the evaluation's methods in the background, and in a JVM
     * whose compiler is still busy with other code (the benchmark's physics runs before it) a fixed
     * count can end before the compiled code is in use.
     *
     * @param warmup evaluations first, not timed
     * @param runs timed evaluations
     * @return the median thread CPU time of one evaluation, ms (CPU time, as {@code ik_solve_ms}:
     *     on the shared machine the wall time mostly measures the other processes; when idle the
     *     two agree)
     */
    public static double medianMillis(int warmup, int runs) {
        List<GraspContact> cs = contacts();
        GraspAnalysis a = new GraspAnalysis(FrictionCone.DEFAULT_EDGES, false, 1, false);
        java.lang.management.ThreadMXBean cpu =
                java.lang.management.ManagementFactory.getThreadMXBean();
        double sink = 0;
        for (int i = 0; i < warmup; i++) {
            sink += a.evaluate(cs, Vec3.ZERO, 3).epsilonL1();
        }
        long best = Long.MAX_VALUE;
        for (int b = 0; b < MAX_BATCHES; b++) {
            long t0 = cpu.getCurrentThreadCpuTime();
            for (int i = 0; i < BATCH; i++) {
                sink += a.evaluate(cs, Vec3.ZERO, 3).epsilonL1();
            }
            long t = cpu.getCurrentThreadCpuTime() - t0;
            if (t > 0.97 * best) {
                break;
            }
            best = Math.min(best, t);
        }
        double[] ms = new double[Math.max(1, runs)];
        for (int i = 0; i < ms.length; i++) {
            long t0 = cpu.getCurrentThreadCpuTime();
            sink += a.evaluate(cs, Vec3.ZERO, 3).epsilonL1();
            ms[i] = (cpu.getCurrentThreadCpuTime() - t0) / 1e6;
        }
        if (Double.isNaN(sink)) {
            throw new IllegalStateException("grasp benchmark: epsilon is NaN");
        }
        Arrays.sort(ms);
        return ms[ms.length / 2];
    }
}
