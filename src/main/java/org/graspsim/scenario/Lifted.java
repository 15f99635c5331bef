package org.graspsim.scenario;

import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Vec3;

/**
 * The body's centre of mass ends at least {@code min} higher (against gravity) than it was at
 * the start: for an object that started on the table, "at least 5 cm above the table" (thesis
 * 7.3.1).
 *
 * @param body the body
 * @param min the least rise, cm
 * @param where the element
 */
public record Lifted(String body, double min, SourceLocation where) implements Expectation {
    /** Checks the components. */
    public Lifted {
        Objects.requireNonNull(body, "body");
        Objects.requireNonNull(where, "where");
    }

    @Override
    public List<String> bodies() {
        return List.of(body);
    }

    @Override
    public Optional<String> mark() {
        return Optional.empty();
    }

    @Override
    public String parameter() {
        return "lifted " + body;
    }

    @Override
    public String criterion() {
        return String.format(Locale.ROOT, ">= %.2f cm rise since the start", min);
    }

    @Override
    public Evaluation begin() {
        return (probe, marks, robot) -> {
            Vec3 start = marks.pose(Marks.START, body).orElseThrow().position();
            Vec3 end = probe.pose(body).position();
            double rise = end.minus(start).dot(probe.up());
            return CheckResult.of(parameter(), rise, "cm", criterion(), rise >= min,
                    "centre of mass from " + start + " to " + end + " cm");
        };
    }
}
