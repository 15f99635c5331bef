package org.graspsim.sweep;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.NavigableMap;
import java.util.TreeMap;
import java.util.TreeSet;

/**
 * {@code report.md} and the plots of a sweep, from its complete results.csv: the success rate per
 * target, each criterion's range, the success rate and each criterion against each varied parameter
 * (in a one-at-a-time design only the variants with the other parameters at their base), and a heat
 * map of the success rate when two parameters vary.
 */
final class SweepReport {
    /** Values with more distinct values than this are binned or scattered, not joined. */
    private static final int DISCRETE = 25;

    private static final int BINS = 8;

    /** One row of results.csv. */
    record Row(
            int index,
            String target,
            int repetition,
            String engine,
            Map<String, Double> parameters,
            Map<String, Double> criteria,
            String status,
            double wall,
            String worker,
            String sha,
            String changes,
            String error) {
        /**
         * What the summary, the plots' series and the heat maps group by: the target, and its
         * engine when the sweep varies the engine.
         */
        String series() {
            return engine.isEmpty() ? target : target + " on " + engine;
        }
    }

    /**
     * The rows of results.csv, sorted by variant.
     *
     * @param parameters the numeric parameter columns (not {@code engine})
     * @param criteria the criteria columns
     * @param rows the rows
     */
    record Data(List<String> parameters, List<String> criteria, List<Row> rows) {
        static Data read(Path csv, List<String> columns, List<String> criteria) {
            List<Row> rows = new ArrayList<>();
            int p0 = ResultsCsv.LEADING.size();
            int c0 = p0 + columns.size();
            int e = columns.indexOf(SweepFile.ENGINE);
            List<String> parameters =
                    columns.stream().filter(c -> !c.equals(SweepFile.ENGINE)).toList();
            int t0 = c0 + criteria.size();
            for (List<String> r : ResultsCsv.rows(csv)) {
                if (r.size() != t0 + ResultsCsv.TRAILING.size()) {
                    continue;
                }
                Map<String, Double> ps = new LinkedHashMap<>();
                for (int i = 0; i < columns.size(); i++) {
                    if (i != e) {
                        ps.put(columns.get(i), number(r.get(p0 + i)));
                    }
                }
                Map<String, Double> cs = new LinkedHashMap<>();
                for (int i = 0; i < criteria.size(); i++) {
                    cs.put(criteria.get(i), number(r.get(c0 + i)));
                }
                rows.add(
                        new Row(
                                Integer.parseInt(r.get(0)),
                                r.get(1),
                                Integer.parseInt(r.get(2)),
                                e < 0 ? "" : r.get(p0 + e),
                                ps,
                                cs,
                                r.get(t0),
                                number(r.get(t0 + 1)),
                                r.get(t0 + 2),
                                r.get(t0 + 3),
                                r.get(t0 + 4),
                                r.get(t0 + 5)));
            }
            rows.sort(Comparator.comparingInt(Row::index));
            return new Data(parameters, criteria, rows);
        }

        private static double number(String s) {
            return s.isEmpty() ? Double.NaN : Double.parseDouble(s);
        }
    }

    private final SweepFile sweep;
    private final Data data;
    private final String where;
    private final Sweep.Options options;
    private final List<String> images = new ArrayList<>();

    SweepReport(SweepFile sweep, Data data, String where, Sweep.Options options) {
        this.sweep = sweep;
        this.data = data;
        this.where = where;
        this.options = options;
    }

    void write(Path dir) {
        StringBuilder md = new StringBuilder();
        md.append("# Sweep `").append(sweep.name()).append("`\n\n");
        if (!sweep.description().isEmpty()) {
            md.append(sweep.description()).append("\n\n");
        }
        SweepFile.Design d = sweep.design();
        md.append(
                String.format(
                        Locale.ROOT,
                        "File `%s`; design %s%s, seed %d, %d"
                                + " repetition(s)%s. %d variants in results.csv, run on %s. Machine: %d cores,"
                                + " load average %.2f at the end; %.1f s of variant wall time in all.%n%n",
                        sweep.file(),
                        d.type().name().toLowerCase(Locale.ROOT),
                        d.type() == SweepFile.Design.Type.RANDOM
                                ? " (" + d.samples() + " samples per" + " target)"
                                : "",
                        d.seed(),
                        d.repetitions(),
                        options.quick() ? ", quick durations" : "",
                        data.rows().size(),
                        where,
                        Runtime.getRuntime().availableProcessors(),
                        ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage(),
                        data.rows().stream()
                                .mapToDouble(Row::wall)
                                .filter(Double::isFinite)
                                .sum()));
        boolean engines = data.rows().stream().anyMatch(r -> !r.engine().isEmpty());
        md.append("| target |").append(engines ? " engine |" : "");
        md.append(" variants | passed | success rate |");
        for (String c : data.criteria()) {
            md.append(' ').append(c).append(" (mean; min..max) |");
        }
        md.append("\n|---|---|---|---|").append(engines ? "---|" : "");
        md.append("---|".repeat(data.criteria().size())).append('\n');
        for (String t : targets()) {
            List<Row> rows = data.rows().stream().filter(r -> r.series().equals(t)).toList();
            long passed = rows.stream().filter(r -> r.status().equals("pass")).count();
            Row first = rows.get(0);
            md.append(
                    String.format(
                            Locale.ROOT,
                            "| %s | %d | %d | %.0f %% |",
                            engines ? first.target() + " | " + first.engine() : t,
                            rows.size(),
                            passed,
                            100.0 * passed / Math.max(1, rows.size())));
            for (String c : data.criteria()) {
                double[] v =
                        rows.stream()
                                .mapToDouble(r -> r.criteria().get(c))
                                .filter(Double::isFinite)
                                .toArray();
                md.append(
                        v.length == 0
                                ? " - |"
                                : String.format(
                                        Locale.ROOT,
                                        " %.3g; %.3g..%.3g |",
                                        mean(v),
                                        min(v),
                                        max(v)));
            }
            md.append('\n');
        }
        List<Row> errors = data.rows().stream().filter(r -> r.status().equals("error")).toList();
        if (!errors.isEmpty()) {
            md.append("\nVariants that could not run:\n\n");
            errors.stream()
                    .limit(20)
                    .forEach(
                            r ->
                                    md.append("- ")
                                            .append(r.index())
                                            .append(" (")
                                            .append(r.changes())
                                            .append("): ")
                                            .append(r.error())
                                            .append('\n'));
        }
        md.append(
                "\nEach row of `results.csv` is reproduced alone by `graspsim scenario FILE"
                        + (engines ? " --engine ENGINE" : "")
                        + " --set CHANGE ...` with the row's "
                        + (engines ? "`engine` and " : "")
                        + "`changes` (scenario targets; the same"
                        + " result and, byte for byte, the timeline whose SHA-256 is"
                        + " `timeline_sha256`).\n");
        try {
            plots(dir);
        } catch (RuntimeException e) {
            md.append("\nPlots could not be drawn: ").append(e.getMessage()).append('\n');
        }
        for (String img : images) {
            md.append("\n![").append(img).append("](").append(img).append(")\n");
        }
        try {
            Files.writeString(dir.resolve("report.md"), md.toString());
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write report.md: " + e.getMessage(), e);
        }
    }

    /** The targets, or with a varied engine each target on each engine, in first-seen order. */
    private List<String> targets() {
        return data.rows().stream().map(Row::series).distinct().toList();
    }

    private List<String> varied() {
        return data.parameters().stream()
                .filter(
                        p ->
                                data.rows().stream()
                                                .map(r -> r.parameters().get(p))
                                                .distinct()
                                                .count()
                                        > 1)
                .toList();
    }

    private void plots(Path dir) {
        List<String> varied = varied();
        for (String p : varied) {
            List<Row> rows = oneAtATime(p);
            boolean discrete =
                    rows.stream().map(r -> r.parameters().get(p)).distinct().count() <= DISCRETE;
            List<SweepPlots.Points> success = new ArrayList<>();
            for (String t : targets()) {
                List<Row> tr = rows.stream().filter(r -> r.series().equals(t)).toList();
                NavigableMap<Double, List<Row>> groups = groups(tr, p, discrete);
                success.add(
                        new SweepPlots.Points(
                                t,
                                groups.keySet().stream().mapToDouble(Double::doubleValue).toArray(),
                                groups.values().stream()
                                        .mapToDouble(
                                                g ->
                                                        g.stream()
                                                                        .filter(
                                                                                r ->
                                                                                        r.status()
                                                                                                .equals(
                                                                                                        "pass"))
                                                                        .count()
                                                                / (double) g.size())
                                        .toArray()));
            }
            String f = "success-vs-" + file(p) + ".png";
            SweepPlots.xy(
                    dir.resolve(f),
                    "Success rate against " + p,
                    p + (discrete ? "" : " (binned)"),
                    "success rate",
                    success,
                    true);
            images.add(f);
            for (String c : data.criteria()) {
                List<SweepPlots.Points> pts = new ArrayList<>();
                for (String t : targets()) {
                    List<Row> tr =
                            rows.stream()
                                    .filter(
                                            r ->
                                                    r.series().equals(t)
                                                            && Double.isFinite(r.criteria().get(c)))
                                    .toList();
                    if (tr.isEmpty()) {
                        continue;
                    }
                    if (discrete) {
                        NavigableMap<Double, List<Row>> g = groups(tr, p, true);
                        pts.add(
                                new SweepPlots.Points(
                                        t,
                                        g.keySet().stream()
                                                .mapToDouble(Double::doubleValue)
                                                .toArray(),
                                        g.values().stream()
                                                .mapToDouble(
                                                        l ->
                                                                mean(
                                                                        l.stream()
                                                                                .mapToDouble(
                                                                                        r ->
                                                                                                r.criteria()
                                                                                                        .get(
                                                                                                                c))
                                                                                .toArray()))
                                                .toArray()));
                    } else {
                        pts.add(
                                new SweepPlots.Points(
                                        t,
                                        tr.stream()
                                                .mapToDouble(r -> r.parameters().get(p))
                                                .toArray(),
                                        tr.stream()
                                                .mapToDouble(r -> r.criteria().get(c))
                                                .toArray()));
                    }
                }
                if (pts.isEmpty()) {
                    continue;
                }
                String cf = file(c) + "-vs-" + file(p) + ".png";
                SweepPlots.xy(
                        dir.resolve(cf),
                        c + " against " + p,
                        p,
                        c + (discrete ? " (mean)" : ""),
                        pts,
                        discrete);
                images.add(cf);
            }
        }
        if (varied.size() == 2 && sweep.design().type() != SweepFile.Design.Type.ONE_AT_A_TIME) {
            heatMaps(dir, varied.get(0), varied.get(1));
        }
    }

    private void heatMaps(Path dir, String px, String py) {
        for (String t : targets()) {
            List<Row> tr = data.rows().stream().filter(r -> r.series().equals(t)).toList();
            Axis ax = new Axis(tr, px);
            Axis ay = new Axis(tr, py);
            Map<List<Double>, int[]> cells = new LinkedHashMap<>();
            for (Row r : tr) {
                List<Double> key =
                        List.of(ax.cell(r.parameters().get(px)), ay.cell(r.parameters().get(py)));
                int[] n = cells.computeIfAbsent(key, k -> new int[2]);
                n[0] += r.status().equals("pass") ? 1 : 0;
                n[1]++;
            }
            double[] x = new double[cells.size()];
            double[] y = new double[cells.size()];
            double[] z = new double[cells.size()];
            int i = 0;
            for (var e : cells.entrySet()) {
                x[i] = e.getKey().get(0);
                y[i] = e.getKey().get(1);
                z[i] = e.getValue()[0] / (double) e.getValue()[1];
                i++;
            }
            String f = "heatmap-" + file(t) + ".png";
            SweepPlots.heat(
                    dir.resolve(f), "Success rate of " + t, px, py, x, y, z, ax.width, ay.width);
            images.add(f);
        }
    }

    /** Cells along one parameter: its distinct values, or equal bins. */
    private static final class Axis {
        final TreeSet<Double> values = new TreeSet<>();
        final boolean discrete;
        final double min;
        final double width;

        Axis(List<Row> rows, String p) {
            rows.forEach(r -> values.add(r.parameters().get(p)));
            discrete = values.size() <= DISCRETE;
            min = values.first();
            double span = values.last() - values.first();
            if (discrete) {
                double gap = Double.POSITIVE_INFINITY;
                Double prev = null;
                for (double v : values) {
                    if (prev != null) {
                        gap = Math.min(gap, v - prev);
                    }
                    prev = v;
                }
                width = Double.isInfinite(gap) ? 1 : gap;
            } else {
                width = span / BINS;
            }
        }

        double cell(double v) {
            if (discrete) {
                return v;
            }
            int b = Math.min(BINS - 1, (int) Math.floor((v - min) / width));
            return min + (b + 0.5) * width;
        }
    }

    /**
     * The rows to plot against {@code p}: all, or in a one-at-a-time design those with the other
     * parameters at their base.
     */
    private List<Row> oneAtATime(String p) {
        if (sweep.design().type() != SweepFile.Design.Type.ONE_AT_A_TIME) {
            return data.rows();
        }
        Map<String, Double> base = new LinkedHashMap<>();
        sweep.parameters().forEach(s -> base.put(s.column(), s.base().orElse(Double.NaN)));
        return data.rows().stream()
                .filter(
                        r ->
                                base.entrySet().stream()
                                        .allMatch(
                                                e ->
                                                        e.getKey().equals(p)
                                                                || e.getValue()
                                                                        .equals(
                                                                                r.parameters()
                                                                                        .get(
                                                                                                e
                                                                                                        .getKey()))))
                .toList();
    }

    private static NavigableMap<Double, List<Row>> groups(
            List<Row> rows, String p, boolean discrete) {
        TreeMap<Double, List<Row>> g = new TreeMap<>();
        if (rows.isEmpty()) {
            return g;
        }
        Axis a = new Axis(rows, p);
        for (Row r : rows) {
            double v = r.parameters().get(p);
            g.computeIfAbsent(discrete ? v : a.cell(v), k -> new ArrayList<>()).add(r);
        }
        return g;
    }

    private static String file(String s) {
        return s.replaceAll("[^A-Za-z0-9.-]+", "_").replaceAll("^_|_$", "");
    }

    private static double mean(double[] v) {
        double s = 0;
        for (double d : v) {
            s += d;
        }
        return v.length == 0 ? Double.NaN : s / v.length;
    }

    private static double min(double[] v) {
        return java.util.Arrays.stream(v).min().orElse(Double.NaN);
    }

    private static double max(double[] v) {
        return java.util.Arrays.stream(v).max().orElse(Double.NaN);
    }
}
