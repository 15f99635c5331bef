package org.graspsim.scenario;

import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;

/**
 * The body's axes lie within {@code max} of a reference body's axes at the end (or at a mark,
 * {@code until}), up to the symmetries of a cube: the angle of the smallest rotation that takes the
 * body's orientation, seen in the reference's frame, onto one of the 24 orientations whose axes lie
 * along the reference's axes, both in their prototype frames (where their geometry is described).
 * For a cube and a plate with a square hole (thesis 7.3.4) it is how far the cube is turned off
 * square to the hole, whichever face leads.
 *
 * <p>With {@code crossing} (an axis of the reference's prototype frame, 0 = x, 1 = y, 2 = z) it is
 * measured instead at the first step at which the body's centre of mass crosses the reference's
 * plane normal to that axis (for a plate: as the cube passes through the hole); a body that never
 * crosses fails.
 *
 * @param body the body, e.g. "cube"
 * @param to the reference, e.g. "plate" (its prototype frame)
 * @param max the largest angle, degrees
 * @param until the mark at which it is measured; empty: at the end of the run
 * @param crossing the plane's normal axis, or empty
 * @param where the element
 */
public record Squared(
        String body,
        String to,
        double max,
        Optional<String> until,
        Optional<Integer> crossing,
        SourceLocation where)
        implements Expectation {
    /** Checks the components. */
    public Squared {
        Objects.requireNonNull(body, "body");
        Objects.requireNonNull(to, "to");
        Objects.requireNonNull(until, "until");
        Objects.requireNonNull(crossing, "crossing");
        Objects.requireNonNull(where, "where");
        if (until.isPresent() && crossing.isPresent()) {
            throw new IllegalArgumentException("until and crossing exclude each other");
        }
    }

    @Override
    public List<String> bodies() {
        return List.of(body, to);
    }

    @Override
    public Optional<String> mark() {
        return Optional.empty();
    }

    @Override
    public String parameter() {
        return body + " off square to " + to;
    }

    @Override
    public String criterion() {
        return String.format(
                Locale.ROOT,
                "<= %.1f deg%s",
                max,
                crossing.map(a -> " as it crosses " + to + "'s " + "xyz".charAt(a) + " = 0 plane")
                        .orElse(Marks.untilText(until)));
    }

    @Override
    public Evaluation begin() {
        if (crossing.isPresent()) {
            return new AtCrossing(crossing.get());
        }
        return (probe, marks, robot) -> {
            Quat rel =
                    prototypeRotation(to, probe, marks)
                            .inverse()
                            .times(prototypeRotation(body, probe, marks))
                            .normalized();
            return result(
                    offSquare(rel),
                    "angle to the nearest orientation with its axes along " + to + "'s");
        };
    }

    private CheckResult result(double angle, String detail) {
        return CheckResult.of(parameter(), angle, "deg", criterion(), angle <= max, detail);
    }

    /** Watches the body's centre for its first crossing of the reference's plane. */
    private final class AtCrossing implements Evaluation {
        private final int axis;
        private double previous = Double.NaN; // cm along the axis, the step before
        private double angle = Double.NaN; // degrees, at the first crossing

        AtCrossing(int axis) {
            this.axis = axis;
        }

        @Override
        public void afterStep(BodyProbe probe) {
            if (!Double.isNaN(angle)) {
                return;
            }
            Pose ref = probe.prototypePose(to);
            double along = ref.inverse().transform(probe.pose(body).position()).get(axis);
            if (!Double.isNaN(previous) && (previous < 0) != (along < 0)) {
                angle =
                        offSquare(
                                ref.rotation()
                                        .inverse()
                                        .times(probe.prototypePose(body).rotation())
                                        .normalized());
            }
            previous = along;
        }

        @Override
        public CheckResult finish(BodyProbe probe, Marks marks, Set<String> robot) {
            if (Double.isNaN(angle)) {
                return CheckResult.of(
                        parameter(),
                        Double.NaN,
                        "deg",
                        criterion(),
                        false,
                        "its centre never crossed " + to + "'s plane");
            }
            return result(angle, "angle to " + to + "'s axes when its centre crossed the plane");
        }
    }

    // A body's prototype frame's orientation at the measuring time: the marks hold the principal
    // frames (centre of mass on the principal axes), which turn with the body by a fixed offset,
    // read from the world now.
    private Quat prototypeRotation(String b, BodyProbe probe, Marks marks) {
        Quat offset = probe.pose(b).rotation().inverse().times(probe.prototypePose(b).rotation());
        return Marks.poseAt(until, b, probe, marks).rotation().times(offset);
    }

    /**
     * The angle from a rotation to the nearest of the 24 rotations that map the coordinate axes
     * onto themselves (signed permutations with determinant +1).
     *
     * @param q the rotation
     * @return degrees, 0..62.8
     */
    static double offSquare(Quat q) {
        Vec3[] c = {q.rotate(Vec3.X), q.rotate(Vec3.Y), q.rotate(Vec3.Z)};
        double[][] r = new double[3][3]; // r[i][j]: row i, column j
        for (int j = 0; j < 3; j++) {
            r[0][j] = c[j].x();
            r[1][j] = c[j].y();
            r[2][j] = c[j].z();
        }
        int[][] perms = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
        int[] parity = {1, 1, 1, -1, -1, -1};
        double best = -1;
        for (int p = 0; p < perms.length; p++) {
            for (int s = 0; s < 8; s++) {
                int[] sign = {(s & 1) == 0 ? 1 : -1, (s & 2) == 0 ? 1 : -1, (s & 4) == 0 ? 1 : -1};
                if (parity[p] * sign[0] * sign[1] * sign[2] != 1) {
                    continue;
                }
                // trace(P^T R) with P[perm[j]][j] = sign[j]
                double t = 0;
                for (int j = 0; j < 3; j++) {
                    t += sign[j] * r[perms[p][j]][j];
                }
                best = Math.max(best, t);
            }
        }
        double cos = Math.max(-1, Math.min(1, (best - 1) / 2));
        return Math.toDegrees(Math.acos(cos));
    }
}
