package org.graspsim.scenario;

import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Vec3;

/**
 * The body's centre of mass crossed a plate's plane inside its hole (thesis 7.3.4). In the
 * plate's prototype frame the hole is centred at the origin and the plate's normal is the local
 * {@code axis}; a crossing is a step at which the centre's coordinate along the axis changed
 * sign; it is inside the hole when the other two coordinates are within ±{@code halfWidth}.
 *
 * @param body the body, e.g. "cube"
 * @param plate the plate, e.g. "plate"
 * @param axis the plate's normal in its prototype frame: 0 = x, 1 = y, 2 = z
 * @param halfWidth half the hole's edge, cm
 * @param where the element
 */
public record PassedThrough(String body, String plate, int axis, double halfWidth,
        SourceLocation where) implements Expectation {
    /** Checks the components. */
    public PassedThrough {
        Objects.requireNonNull(body, "body");
        Objects.requireNonNull(plate, "plate");
        Objects.requireNonNull(where, "where");
        if (axis < 0 || axis > 2) {
            throw new IllegalArgumentException("axis must be 0, 1 or 2: " + axis);
        }
    }

    @Override
    public List<String> bodies() {
        return List.of(body, plate);
    }

    @Override
    public Optional<String> mark() {
        return Optional.empty();
    }

    @Override
    public String parameter() {
        return body + " through the hole of " + plate;
    }

    @Override
    public String criterion() {
        return String.format(Locale.ROOT, "centre of mass crosses the plate's plane within"
                + " ±%.2f cm of the hole's centre", halfWidth);
    }

    @Override
    public Evaluation begin() {
        return new Crossing();
    }

    /** Watches for the crossing with the smallest offset from the hole's centre. */
    private final class Crossing implements Evaluation {
        private double previous = Double.NaN;
        private double bestOffset = Double.NaN; // cm, at the crossing closest to the centre
        private double crossedAt = Double.NaN;
        private int steps;

        @Override
        public void afterStep(BodyProbe probe) {
            steps++;
            Vec3 local = probe.prototypePose(plate).inverse()
                    .transform(probe.pose(body).position());
            double along = local.get(axis);
            if (!Double.isNaN(previous) && (previous < 0) != (along < 0)) {
                double offset = Math.max(Math.abs(local.get((axis + 1) % 3)),
                        Math.abs(local.get((axis + 2) % 3)));
                if (Double.isNaN(bestOffset) || offset < bestOffset) {
                    bestOffset = offset;
                    crossedAt = steps;
                }
            }
            previous = along;
        }

        @Override
        public CheckResult finish(BodyProbe probe, Marks marks, Set<String> robot) {
            String detail = Double.isNaN(bestOffset)
                    ? body + "'s centre never crossed the plane of " + plate
                    : String.format(Locale.ROOT, "crossed at step %.0f, %.2f cm from the hole's"
                            + " centre", crossedAt, bestOffset);
            return CheckResult.of(parameter(), bestOffset, "cm", criterion(),
                    bestOffset <= halfWidth, detail);
        }
    }
}
