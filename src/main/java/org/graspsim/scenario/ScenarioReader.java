package org.graspsim.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.graspsim.core.InputFileException;
import org.graspsim.core.Problem;
import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;

/**
 * Reads a scenario file ({@code docs/scenario-format.md}). Every problem of the file is reported at
 * once, each with its line, column and element and what would be valid. Joint and body names are
 * checked against the world when the scenario starts ({@link ScenarioRunner}).
 */
public final class ScenarioReader {
    private static final Map<String, Set<String>> ATTRIBUTES =
            Map.ofEntries(
                    Map.entry("scenario", Set.of("world")),
                    Map.entry("description", Set.of()),
                    Map.entry("robot", Set.of("root")),
                    Map.entry("settings", Set.of("timestep", "iterations")),
                    Map.entry("move", Set.of("duration", "quick")),
                    Map.entry("target", Set.of("joint", "angle")),
                    Map.entry(
                            "moveTo",
                            Set.of("body", "duration", "quick", "position", "rotation", "frame")),
                    Map.entry(
                            "moveBy",
                            Set.of("body", "duration", "quick", "position", "rotation", "frame")),
                    Map.entry("wait", Set.of("duration", "quick")),
                    Map.entry("mark", Set.of("name")),
                    Map.entry("expect", Set.of()),
                    Map.entry("lifted", Set.of("body", "min", "until")),
                    Map.entry("held", Set.of("body", "by", "since", "maxMove", "until")),
                    Map.entry("turned", Set.of("body", "relativeTo", "since", "min", "until")),
                    Map.entry("restsOn", Set.of("body", "on", "maxSpeed")),
                    Map.entry("squared", Set.of("body", "to", "max", "until", "crossing")),
                    Map.entry(
                            "passedThrough",
                            Set.of("body", "plate", "axis", "halfWidth", "beyond")),
                    Map.entry("forceClosure", Set.of("body", "since")),
                    Map.entry("epsilon", Set.of("body", "min")));
    private static final List<String> PHASES = List.of("move", "moveTo", "moveBy", "wait", "mark");
    private static final List<String> CHECKS =
            List.of(
                    "lifted",
                    "held",
                    "turned",
                    "restsOn",
                    "squared",
                    "passedThrough",
                    "forceClosure",
                    "epsilon");

    private final List<Problem> problems = new ArrayList<>();
    private final Set<String> marks = new HashSet<>();

    /** the marks in the order of the phases, {@link Marks#START} first */
    private final List<String> markOrder = new ArrayList<>();

    private ScenarioReader() {}

    /**
     * Reads a scenario file.
     *
     * @param file the file
     * @return the scenario
     * @throws InputFileException listing every problem of the file
     */
    public static Scenario read(Path file) {
        XmlNode root = XmlNode.read(file);
        return new ScenarioReader().scenario(file, root);
    }

    private Scenario scenario(Path file, XmlNode root) {
        if (!root.name().equals("scenario")) {
            throw new InputFileException(
                    root.where(),
                    "the root element is <"
                            + root.name()
                            + ">; a scenario file's root is <scenario>");
        }
        checkAttributes(root);
        Path world = required(root, "world").map(w -> resolve(file, w)).orElse(Path.of("?"));
        String description = "";
        List<String> robots = new ArrayList<>();
        Optional<Double> timestep = Optional.empty();
        Optional<Integer> iterations = Optional.empty();
        List<Phase> phases = new ArrayList<>();
        List<Expectation> expectations = new ArrayList<>();
        boolean seenExpect = false;
        marks.add(Marks.START);
        markOrder.add(Marks.START);
        for (XmlNode c : root.children()) {
            checkAttributes(c);
            switch (c.name()) {
                case "description" -> description = c.text();
                case "robot" -> required(c, "root").ifPresent(robots::add);
                case "settings" -> {
                    timestep =
                            c.attribute("timestep")
                                    .flatMap(v -> number(c, "timestep", v))
                                    .filter(
                                            v ->
                                                    ranged(
                                                            c,
                                                            "timestep",
                                                            v,
                                                            org.graspsim.core.Bounds.TIMESTEP));
                    iterations = c.attribute("iterations").flatMap(v -> count(c, v));
                }
                case "move", "moveTo", "moveBy", "wait", "mark" -> {
                    if (seenExpect) {
                        problem(
                                c.where(),
                                "<"
                                        + c.name()
                                        + "> after <expect>: the phases come"
                                        + " before the criteria");
                    }
                    phase(c).ifPresent(phases::add);
                }
                case "expect" -> {
                    if (seenExpect) {
                        problem(c.where(), "a second <expect>: put every criterion in one");
                    }
                    seenExpect = true;
                    for (XmlNode e : c.children()) {
                        checkAttributes(e);
                        expectation(e).ifPresent(expectations::add);
                    }
                }
                default ->
                        problem(
                                c.where(),
                                "unknown element <"
                                        + c.name()
                                        + "> in"
                                        + " <scenario>; valid: description, robot, settings, "
                                        + String.join(", ", PHASES)
                                        + ", expect");
            }
        }
        if (robots.isEmpty()) {
            problem(
                    root.where(),
                    "<scenario> names no robot: add <robot root=\"hand\"/> (and"
                            + " <robot root=\"arm\"/> for the arm's joints)");
        }
        if (phases.isEmpty()) {
            problem(
                    root.where(),
                    "<scenario> has no phase: add <move>, <moveTo>, <moveBy>,"
                            + " <wait> or <mark>");
        }
        if (!problems.isEmpty()) {
            throw new InputFileException(problems);
        }
        return new Scenario(
                file, world, description, robots, timestep, iterations, phases, expectations);
    }

    private static Path resolve(Path file, String world) {
        Path dir = file.toAbsolutePath().getParent();
        return dir == null ? Path.of(world) : dir.resolve(world).normalize();
    }

    private Optional<Phase> phase(XmlNode c) {
        switch (c.name()) {
            case "move" -> {
                Optional<Double> d = duration(c, "duration");
                double quick = duration(c, "quick").orElse(d.orElse(0.0));
                List<TargetSetting> targets = targets(c);
                if (c.children().isEmpty()) {
                    problem(c.where(), "<move> has no <target joint=\"...\" angle=\"...\"/>");
                }
                return d.map(v -> new Phase.Move(targets, v, quick, c.where()));
            }
            case "moveTo", "moveBy" -> {
                return cartesian(c);
            }
            case "wait" -> {
                Optional<Double> d = duration(c, "duration");
                double quick = duration(c, "quick").orElse(d.orElse(0.0));
                noChildren(c);
                return d.map(v -> new Phase.Wait(v, quick, c.where()));
            }
            default -> {
                noChildren(c);
                Optional<String> name = required(c, "name");
                name.filter(n -> !marks.add(n))
                        .ifPresent(
                                n ->
                                        problem(
                                                c.where(),
                                                "mark '"
                                                        + n
                                                        + "' is taken twice ('"
                                                        + Marks.START
                                                        + "' is the implicit"
                                                        + " mark at time 0)"));
                name.filter(n -> !markOrder.contains(n)).ifPresent(markOrder::add);
                return name.map(n -> new Phase.Mark(n, c.where()));
            }
        }
    }

    /** The {@code <target>} children of a move. */
    private List<TargetSetting> targets(XmlNode c) {
        List<TargetSetting> targets = new ArrayList<>();
        Set<String> seen = new HashSet<>();
        for (XmlNode t : c.children()) {
            checkAttributes(t);
            if (!t.name().equals("target")) {
                problem(
                        t.where(),
                        "unknown element <"
                                + t.name()
                                + "> in <"
                                + c.name()
                                + ">;"
                                + " valid: target");
                continue;
            }
            Optional<String> joint = required(t, "joint");
            Optional<Double> angle = required(t, "angle").flatMap(v -> number(t, "angle", v));
            joint.filter(j -> !seen.add(j))
                    .ifPresent(
                            j ->
                                    problem(
                                            t.where(),
                                            "joint '"
                                                    + j
                                                    + "' has two targets in one <"
                                                    + c.name()
                                                    + ">"));
            if (joint.isPresent() && angle.isPresent()) {
                targets.add(new TargetSetting(joint.get(), angle.get(), t.where()));
            }
        }
        return targets;
    }

    /**
     * {@code <moveTo>} / {@code <moveBy>}: body, duration, position "x y z", rotation "ax ay az
     * deg".
     */
    private Optional<Phase> cartesian(XmlNode c) {
        List<TargetSetting> targets = targets(c);
        boolean relative = c.name().equals("moveBy");
        Optional<String> body = required(c, "body");
        Optional<Double> d = duration(c, "duration");
        double quick = duration(c, "quick").orElse(d.orElse(0.0));
        int before = problems.size();
        Optional<Vec3> position =
                c.attribute("position")
                        .flatMap(v -> numbers(c, "position", v, 3, "x y z in cm"))
                        .map(n -> new Vec3(n[0], n[1], n[2]));
        Optional<Quat> rotation =
                c.attribute("rotation")
                        .flatMap(
                                v ->
                                        numbers(
                                                c,
                                                "rotation",
                                                v,
                                                4,
                                                "an axis and an angle \"ax ay az degrees\""))
                        .flatMap(
                                n -> {
                                    if (Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) < 1e-9) {
                                        problem(
                                                c.where(),
                                                "<"
                                                        + c.name()
                                                        + "> rotation=\""
                                                        + c.attribute("rotation").get()
                                                        + "\": the axis is zero");
                                        return Optional.empty();
                                    }
                                    return Optional.of(
                                            Quat.fromAxisAngleDegrees(
                                                    new Vec3(n[0], n[1], n[2]), n[3]));
                                });
        if (c.attribute("position").isEmpty() && c.attribute("rotation").isEmpty()) {
            problem(
                    c.where(),
                    "<"
                            + c.name()
                            + "> needs position=\"x y z\" (cm) or rotation=\"ax"
                            + " ay az degrees\", or both");
        }
        Optional<String> frame = c.attribute("frame").map(String::trim).filter(f -> !f.isEmpty());
        if (body.isEmpty() || d.isEmpty() || problems.size() > before) {
            return Optional.empty();
        }
        return Optional.of(
                new Phase.CartesianMove(
                        body.get(),
                        relative,
                        position,
                        rotation,
                        frame,
                        targets,
                        d.get(),
                        quick,
                        c.where()));
    }

    private Optional<double[]> numbers(
            XmlNode e, String attribute, String v, int count, String what) {
        String[] parts = v.trim().split("[\\s,]+");
        double[] out = new double[count];
        boolean ok = parts.length == count;
        for (int i = 0; ok && i < count; i++) {
            try {
                out[i] = Double.parseDouble(parts[i]);
                ok = Double.isFinite(out[i]);
            } catch (NumberFormatException x) {
                ok = false;
            }
        }
        if (!ok) {
            problem(
                    e.where(),
                    "<"
                            + e.name()
                            + "> "
                            + attribute
                            + "=\""
                            + v
                            + "\": expected "
                            + count
                            + " finite numbers, "
                            + what);
            return Optional.empty();
        }
        return Optional.of(out);
    }

    private Optional<Expectation> expectation(XmlNode e) {
        noChildren(e);
        SourceLocation w = e.where();
        switch (e.name()) {
            case "lifted" -> {
                var body = required(e, "body");
                var min = required(e, "min").flatMap(v -> number(e, "min", v));
                var until = until(e, Marks.START);
                return body.isPresent() && min.isPresent() && until.isPresent()
                        ? Optional.of(new Lifted(body.get(), min.get(), until.get(), w))
                        : Optional.empty();
            }
            case "held" -> {
                var body = required(e, "body");
                var by = required(e, "by");
                var since = mark(e);
                var max =
                        required(e, "maxMove")
                                .flatMap(v -> number(e, "maxMove", v))
                                .filter(v -> positive(e, "maxMove", v, "cm"));
                var until = since.flatMap(m -> until(e, m));
                return body.isPresent()
                                && by.isPresent()
                                && since.isPresent()
                                && max.isPresent()
                                && until.isPresent()
                        ? Optional.of(
                                new Held(
                                        body.get(),
                                        by.get(),
                                        since.get(),
                                        max.get(),
                                        until.get(),
                                        w))
                        : Optional.empty();
            }
            case "turned" -> {
                var body = required(e, "body");
                var rel = required(e, "relativeTo");
                var since = mark(e);
                var min = required(e, "min").flatMap(v -> number(e, "min", v));
                var until = since.flatMap(m -> until(e, m));
                return body.isPresent()
                                && rel.isPresent()
                                && since.isPresent()
                                && min.isPresent()
                                && until.isPresent()
                        ? Optional.of(
                                new Turned(
                                        body.get(),
                                        rel.get(),
                                        since.get(),
                                        min.get(),
                                        until.get(),
                                        w))
                        : Optional.empty();
            }
            case "squared" -> {
                var body = required(e, "body");
                var to = required(e, "to");
                var max =
                        required(e, "max")
                                .flatMap(v -> number(e, "max", v))
                                .filter(v -> nonNegative(e, "max", v, "deg"));
                var until = until(e, Marks.START);
                Optional<Optional<Integer>> crossing = Optional.of(Optional.empty());
                if (e.attribute("crossing").isPresent()) {
                    Optional<Integer> a = e.attribute("crossing").flatMap(v -> axis(e, v));
                    crossing = a.isPresent() ? Optional.of(a) : Optional.empty();
                }
                if (e.attribute("crossing").isPresent() && e.attribute("until").isPresent()) {
                    problem(
                            e.where(),
                            "<squared> has both until= and crossing=; expected one of them (a"
                                    + " mark, or the axis of the plane it crosses)");
                    return Optional.empty();
                }
                return body.isPresent()
                                && to.isPresent()
                                && max.isPresent()
                                && until.isPresent()
                                && crossing.isPresent()
                        ? Optional.of(
                                new Squared(
                                        body.get(),
                                        to.get(),
                                        max.get(),
                                        until.get(),
                                        crossing.get(),
                                        w))
                        : Optional.empty();
            }
            case "restsOn" -> {
                var body = required(e, "body");
                var on = required(e, "on");
                var speed =
                        required(e, "maxSpeed")
                                .flatMap(v -> number(e, "maxSpeed", v))
                                .filter(v -> positive(e, "maxSpeed", v, "cm/s"));
                return body.isPresent() && on.isPresent() && speed.isPresent()
                        ? Optional.of(new RestsOn(body.get(), on.get(), speed.get(), w))
                        : Optional.empty();
            }
            case "passedThrough" -> {
                var body = required(e, "body");
                var plate = required(e, "plate");
                var axis = required(e, "axis").flatMap(v -> axis(e, v));
                var half =
                        required(e, "halfWidth")
                                .flatMap(v -> number(e, "halfWidth", v))
                                .filter(v -> positive(e, "halfWidth", v, "cm"));
                Optional<Double> beyond =
                        e.attribute("beyond").isEmpty()
                                ? Optional.of(0.0)
                                : e.attribute("beyond")
                                        .flatMap(v -> number(e, "beyond", v))
                                        .filter(v -> nonNegative(e, "beyond", v, "cm"));
                return body.isPresent()
                                && plate.isPresent()
                                && axis.isPresent()
                                && half.isPresent()
                                && beyond.isPresent()
                        ? Optional.of(
                                new PassedThrough(
                                        body.get(),
                                        plate.get(),
                                        axis.get(),
                                        half.get(),
                                        beyond.get(),
                                        w))
                        : Optional.empty();
            }
            case "forceClosure" -> {
                var body = required(e, "body");
                var since = mark(e);
                return body.isPresent() && since.isPresent()
                        ? Optional.of(new ForceClosure(body.get(), since.get(), w))
                        : Optional.empty();
            }
            case "epsilon" -> {
                var body = required(e, "body");
                var min = required(e, "min").flatMap(v -> number(e, "min", v));
                return body.isPresent() && min.isPresent()
                        ? Optional.of(new Epsilon(body.get(), min.get(), w))
                        : Optional.empty();
            }
            default -> {
                problem(
                        w,
                        "unknown criterion <"
                                + e.name()
                                + "> in <expect>; valid: "
                                + String.join(", ", CHECKS));
                return Optional.empty();
            }
        }
    }

    /**
     * The optional {@code until} mark of a criterion: empty inside when it is absent (measured at
     * the end); it must be taken after {@code since} (the order of the phases).
     */
    private Optional<Optional<String>> until(XmlNode e, String since) {
        Optional<String> until = e.attribute("until");
        if (until.isEmpty()) {
            return Optional.of(Optional.empty());
        }
        String u = until.get();
        if (!marks.contains(u)) {
            problem(
                    e.where(),
                    "<"
                            + e.name()
                            + "> until=\""
                            + u
                            + "\": no <mark> before"
                            + " <expect> takes it; marks: "
                            + marks.stream().sorted().toList());
            return Optional.empty();
        }
        if (markOrder.indexOf(u) <= markOrder.indexOf(since)) {
            problem(
                    e.where(),
                    "<"
                            + e.name()
                            + "> until=\""
                            + u
                            + "\": expected a mark"
                            + " taken after '"
                            + since
                            + "'; the marks in order: "
                            + markOrder);
            return Optional.empty();
        }
        return Optional.of(until);
    }

    private Optional<String> mark(XmlNode e) {
        Optional<String> since = required(e, "since");
        since.filter(s -> !marks.contains(s))
                .ifPresent(
                        s ->
                                problem(
                                        e.where(),
                                        "<"
                                                + e.name()
                                                + "> refers to mark '"
                                                + s
                                                + "', which no <mark> before <expect> takes; marks: "
                                                + marks.stream().sorted().toList()));
        return since.filter(marks::contains);
    }

    private Optional<Integer> axis(XmlNode e, String v) {
        int i = List.of("x", "y", "z").indexOf(v.trim());
        if (i < 0) {
            problem(
                    e.where(),
                    "<"
                            + e.name()
                            + "> axis=\""
                            + v
                            + "\": expected x, y or z"
                            + " (the plate's normal in its prototype frame)");
            return Optional.empty();
        }
        return Optional.of(i);
    }

    private Optional<Double> duration(XmlNode e, String attribute) {
        Optional<String> v =
                attribute.equals("duration") ? required(e, attribute) : e.attribute(attribute);
        return v.flatMap(s -> number(e, attribute, s))
                .filter(
                        d -> {
                            if (d < 0 || d > 3600) {
                                problem(
                                        e.where(),
                                        "<"
                                                + e.name()
                                                + "> "
                                                + attribute
                                                + "=\""
                                                + format(d)
                                                + "\": expected seconds in 0..3600");
                                return false;
                            }
                            return true;
                        });
    }

    private Optional<Double> number(XmlNode e, String attribute, String v) {
        try {
            double d = Double.parseDouble(v.trim());
            if (Double.isFinite(d)) {
                return Optional.of(d);
            }
        } catch (NumberFormatException x) {
            // reported below
        }
        problem(
                e.where(),
                "<"
                        + e.name()
                        + "> "
                        + attribute
                        + "=\""
                        + v
                        + "\": expected a"
                        + " finite number");
        return Optional.empty();
    }

    private boolean positive(XmlNode e, String attribute, double v, String unit) {
        if (v > 0) {
            return true;
        }
        problem(
                e.where(),
                "<"
                        + e.name()
                        + "> "
                        + attribute
                        + "=\""
                        + format(v)
                        + "\": expected"
                        + " a positive number of "
                        + unit);
        return false;
    }

    private boolean nonNegative(XmlNode e, String attribute, double v, String unit) {
        if (v >= 0) {
            return true;
        }
        problem(
                e.where(),
                "<"
                        + e.name()
                        + "> "
                        + attribute
                        + "=\""
                        + format(v)
                        + "\": expected"
                        + " zero or a positive number of "
                        + unit);
        return false;
    }

    private boolean ranged(
            XmlNode e, String attribute, double v, org.graspsim.core.Bounds.Range range) {
        if (range.contains(v)) {
            return true;
        }
        problem(
                e.where(),
                "<"
                        + e.name()
                        + "> "
                        + attribute
                        + "=\""
                        + format(v)
                        + "\": expected"
                        + " "
                        + range.describe());
        return false;
    }

    private Optional<Integer> count(XmlNode e, String v) {
        try {
            int n = Integer.parseInt(v.trim());
            if (org.graspsim.core.Bounds.ITERATIONS.contains(n)) {
                return Optional.of(n);
            }
        } catch (NumberFormatException x) {
            // reported below
        }
        problem(
                e.where(),
                "<"
                        + e.name()
                        + "> iterations=\""
                        + v
                        + "\": expected a whole number"
                        + " in "
                        + org.graspsim.core.Bounds.ITERATIONS.describe());
        return Optional.empty();
    }

    private Optional<String> required(XmlNode e, String attribute) {
        Optional<String> v = e.attribute(attribute).map(String::trim).filter(s -> !s.isEmpty());
        if (v.isEmpty()) {
            problem(e.where(), "<" + e.name() + "> needs the attribute " + attribute);
        }
        return v;
    }

    private void noChildren(XmlNode e) {
        for (XmlNode c : e.children()) {
            problem(
                    c.where(),
                    "<" + e.name() + "> takes no child elements, found <" + c.name() + ">");
        }
    }

    private void checkAttributes(XmlNode e) {
        Set<String> valid = ATTRIBUTES.get(e.name());
        if (valid == null) {
            return; // the element itself is reported where it is not expected
        }
        for (String a : e.attributes().keySet()) {
            if (!valid.contains(a)) {
                problem(
                        e.where(),
                        "<"
                                + e.name()
                                + "> has no attribute "
                                + a
                                + (valid.isEmpty()
                                        ? ""
                                        : "; valid: "
                                                + String.join(
                                                        ", ", valid.stream().sorted().toList())));
            }
        }
    }

    private void problem(SourceLocation where, String message) {
        problems.add(new Problem(where, message));
    }

    private static String format(double v) {
        return String.format(Locale.ROOT, "%s", v);
    }
}
