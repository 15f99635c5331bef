package org.graspsim.sweep;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.SplittableRandom;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.graspsim.core.InputFileException;
import org.graspsim.core.Problem;
import org.graspsim.experiment.SettingsTrials;
import org.graspsim.scenario.Expectation;
import org.graspsim.scenario.Scenario;
import org.graspsim.scenario.ScenarioReader;
import org.graspsim.world.PhysicsEngine;

/**
 * Expands a sweep file's design into its variants, and names the criteria columns. A varied engine
 * is crossed with the design whatever its type: per target, every variant of the design runs on
 * each engine in turn (the same values on each, so the engines are compared on the same variants).
 * Random values come from a {@link SplittableRandom} seeded with the design's seed, drawn in a
 * fixed order (per target: variant by variant, parameter by parameter), so the same file always
 * gives the same variants; every target of a random design gets the same draws.
 */
public final class Variants {
    private static final Pattern VAR = Pattern.compile("\\$\\{([^}]*)}");

    private Variants() {}

    /**
     * The variants of a sweep.
     *
     * @param sweep the sweep
     * @param quick whether the quick durations apply
     * @return the variants, numbered from 1
     * @throws InputFileException if a parameter's value does not fit (located at the parameter)
     */
    public static List<Variant> expand(SweepFile sweep, boolean quick) {
        List<Variant> out = new ArrayList<>();
        List<Problem> problems = new ArrayList<>();
        List<PhysicsEngine> engines =
                sweep.engines().isEmpty()
                        ? java.util.Collections.singletonList(null)
                        : sweep.engines();
        for (SweepFile.TargetSpec t : sweep.targets()) {
            for (PhysicsEngine engine : engines) {
                for (double[] combo : combinations(sweep)) {
                    for (int rep = 1; rep <= sweep.design().repetitions(); rep++) {
                        List<Change> changes = new ArrayList<>();
                        Map<String, Double> values = new LinkedHashMap<>();
                        for (int i = 0; i < combo.length; i++) {
                            SweepFile.ParameterSpec p = sweep.parameters().get(i);
                            try {
                                changes.add(new Change(fill(p.path(), t), p.op(), combo[i]));
                            } catch (org.graspsim.core.InputException e) {
                                problems.add(new Problem(p.where(), e.getMessage()));
                            }
                            values.put(p.column(), combo[i]);
                        }
                        out.add(
                                new Variant(
                                        out.size() + 1,
                                        t.label(),
                                        t.kind(),
                                        t.file().toString(),
                                        t.experiment(),
                                        rep,
                                        new Changes(changes),
                                        values,
                                        quick,
                                        t.vars(),
                                        engine));
                    }
                }
            }
        }
        if (!problems.isEmpty()) {
            throw new InputFileException(problems.stream().distinct().toList());
        }
        return out;
    }

    private static String fill(String path, SweepFile.TargetSpec t) {
        Matcher m = VAR.matcher(path);
        StringBuilder b = new StringBuilder();
        while (m.find()) {
            m.appendReplacement(b, Matcher.quoteReplacement(t.vars().get(m.group(1))));
        }
        m.appendTail(b);
        return b.toString();
    }

    /** Each variant's parameter values, in parameter order, for one target. */
    private static List<double[]> combinations(SweepFile sweep) {
        List<SweepFile.ParameterSpec> ps = sweep.parameters();
        SplittableRandom random = new SplittableRandom(sweep.design().seed());
        List<double[]> out = new ArrayList<>();
        switch (sweep.design().type()) {
            case RANDOM -> {
                for (int s = 0; s < sweep.design().samples(); s++) {
                    double[] v = new double[ps.size()];
                    for (int i = 0; i < v.length; i++) {
                        v[i] = draw(ps.get(i).values(), random);
                    }
                    out.add(v);
                }
            }
            case GRID -> {
                List<List<Double>> lists = new ArrayList<>();
                ps.forEach(p -> lists.add(listed(p.values(), random)));
                out.add(new double[ps.size()]);
                for (int i = 0; i < ps.size(); i++) {
                    List<double[]> next = new ArrayList<>();
                    for (double[] partial : out) {
                        for (double d : lists.get(i)) {
                            double[] c = partial.clone();
                            c[i] = d;
                            next.add(c);
                        }
                    }
                    out = next;
                }
            }
            default -> {
                double[] base = ps.stream().mapToDouble(p -> p.base().orElseThrow()).toArray();
                Set<List<Double>> seen = new LinkedHashSet<>();
                if (ps.isEmpty()) {
                    out.add(base);
                }
                for (int i = 0; i < ps.size(); i++) {
                    for (double d : listed(ps.get(i).values(), random)) {
                        double[] c = base.clone();
                        c[i] = d;
                        List<Double> key = new ArrayList<>();
                        for (double x : c) {
                            key.add(x);
                        }
                        if (seen.add(key)) {
                            out.add(c);
                        }
                    }
                }
            }
        }
        return out;
    }

    private static List<Double> listed(SweepFile.Values v, SplittableRandom random) {
        if (v instanceof SweepFile.Listed l) {
            return l.values();
        }
        List<Double> out = new ArrayList<>();
        for (int i = 0; i < v.count(); i++) {
            out.add(draw(v, random));
        }
        return out;
    }

    private static double draw(SweepFile.Values v, SplittableRandom random) {
        if (v instanceof SweepFile.Listed l) {
            return l.values().get(random.nextInt(l.values().size()));
        } else if (v instanceof SweepFile.Uniform u) {
            return u.max() == u.min()
                    ? u.min()
                    : u.min() + (u.max() - u.min()) * random.nextDouble();
        }
        SweepFile.Normal n = (SweepFile.Normal) v;
        return n.mean() + n.sd() * gaussian(random);
    }

    /** A standard normal number (Box-Muller, from two uniform draws). */
    private static double gaussian(SplittableRandom random) {
        double u = 1 - random.nextDouble();
        double w = random.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * w);
    }

    /**
     * The criteria columns of results.csv: every target's criteria, with a target's {@code ${NAME}}
     * values written back as {@code ${NAME}} so that targets share columns.
     *
     * @param sweep the sweep
     * @return the column names, in first-seen order
     * @throws InputFileException if a scenario file is broken
     */
    public static List<String> criteria(SweepFile sweep) {
        Set<String> out = new LinkedHashSet<>();
        for (SweepFile.TargetSpec t : sweep.targets()) {
            if (t.kind() == SweepFile.Kind.EXPERIMENT) {
                out.addAll(SettingsTrials.columns(t.experiment()));
            } else {
                Scenario s = ScenarioReader.read(t.file());
                for (Expectation x : s.expectations()) {
                    out.add(generic(x.parameter(), t.vars()));
                }
            }
        }
        return List.copyOf(out);
    }

    /**
     * A criterion's name with a target's variable values replaced by their names.
     *
     * @param name e.g. "lifted cube"
     * @param vars e.g. object=cube
     * @return e.g. "lifted ${object}"
     */
    public static String generic(String name, Map<String, String> vars) {
        String n = name;
        for (var e : vars.entrySet()) {
            n =
                    n.replaceAll(
                            "(?<![A-Za-z0-9_/-])"
                                    + Pattern.quote(e.getValue())
                                    + "(?![A-Za-z0-9_/-])",
                            Matcher.quoteReplacement("${" + e.getKey() + "}"));
        }
        return n;
    }
}
