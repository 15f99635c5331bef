package org.graspsim.sweep;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.graspsim.core.InputException;

/**
 * Runs a sweep: expands its variants, skips those already in {@code results.csv} with {@code
 * --resume}, runs the rest on an executor while appending each row as it arrives, then writes
 * {@code report.md} and the plots from the complete results.
 */
public final class Sweep {
    /**
     * How the sweep runs.
     *
     * @param out the output directory
     * @param resume whether to skip variants already in results.csv
     * @param quick whether the quick durations apply
     */
    public record Options(Path out, boolean resume, boolean quick) {}

    /**
     * What came out.
     *
     * @param variants every variant of the sweep
     * @param ran how many ran now
     * @param skipped how many were already in the results
     * @param passed how many passed (of all rows)
     * @param errors how many could not run (of all rows)
     */
    public record Summary(int variants, int ran, int skipped, int passed, int errors) {}

    private Sweep() {}

    /**
     * The order variants are handed to the workers: the first of each target (on each engine, when
     * the engine varies), then the second of each, and so on, so that an interrupted sweep has
     * results for every target (their numbers stay in design order).
     *
     * @param variants the variants in design order
     * @return the same variants, interleaved across targets
     */
    static List<Variant> interleaved(List<Variant> variants) {
        Map<String, Integer> count = new HashMap<>();
        Map<Variant, Integer> ordinal = new HashMap<>();
        for (Variant v : variants) {
            ordinal.put(
                    v,
                    count.merge(
                            v.label() + "\u0000" + v.file() + "\u0000" + v.engineName(),
                            1,
                            Integer::sum));
        }
        return variants.stream()
                .sorted(
                        java.util.Comparator.comparingInt((Variant v) -> ordinal.get(v))
                                .thenComparingInt(Variant::index))
                .toList();
    }

    /** A variant's changes as the resume check compares them: its engine, if varied, first. */
    private static String ran(String changes, String engine) {
        return engine.isEmpty() ? changes : "--engine " + engine + " " + changes;
    }

    /**
     * Runs a sweep.
     *
     * @param sweep the sweep file
     * @param options where and how
     * @param executor where the variants run
     * @param err the progress bar's terminal
     * @return the summary
     * @throws InputException for bad input or existing results without --resume
     * @throws InterruptedException if interrupted
     */
    public static Summary run(
            SweepFile sweep, Options options, VariantExecutor executor, PrintWriter err)
            throws InterruptedException {
        List<Variant> variants = Variants.expand(sweep, options.quick());
        List<String> parameters = sweep.parameterColumns();
        List<String> criteria = Variants.criteria(sweep);
        Path csv = options.out().resolve("results.csv");
        Map<Integer, String> done = new HashMap<>();
        if (java.nio.file.Files.exists(csv)) {
            if (!options.resume()) {
                throw new InputException(
                        csv
                                + " exists: give --resume to run only the variants"
                                + " missing from it, or another --out");
            }
        }
        List<Variant> todo;
        try (ResultsCsv results = ResultsCsv.open(csv, parameters, criteria)) {
            List<String> header = ResultsCsv.header(parameters, criteria);
            int changesAt = header.indexOf("changes");
            int engineAt = header.indexOf(SweepFile.ENGINE);
            int line = 1;
            for (List<String> row : ResultsCsv.rows(csv)) {
                line++;
                if (row.size() != header.size()
                        || !row.get(0).matches("[1-9][0-9]*")
                        || done.put(
                                        Integer.parseInt(row.get(0)),
                                        ran(
                                                row.get(changesAt),
                                                engineAt < 0 ? "" : row.get(engineAt)))
                                != null) {
                    throw new InputException(
                            csv
                                    + ":"
                                    + line
                                    + ": not a row of this sweep (or"
                                    + " a variant twice): expected "
                                    + header.size()
                                    + " fields"
                                    + " starting with a new variant number; repair or remove the line");
                }
            }
            for (Variant v : variants) {
                String had = done.get(v.index());
                String now = ran(v.changes().toString(), v.engineName());
                if (had != null && !had.equals(now)) {
                    throw new InputException(
                            csv
                                    + ": variant "
                                    + v.index()
                                    + " was run with '"
                                    + had
                                    + "', but the sweep file now gives '"
                                    + now
                                    + "'; give another --out");
                }
            }
            todo =
                    interleaved(
                            variants.stream().filter(v -> !done.containsKey(v.index())).toList());
            Progress progress = new Progress(err, variants.size(), variants.size() - todo.size());
            progress.draw();
            Thread hook = new Thread(results::close, "sweep-results-close");
            Runtime.getRuntime().addShutdownHook(hook);
            try {
                executor.run(
                        todo,
                        (v, r) -> {
                            results.append(v, r);
                            progress.finished(r);
                        });
            } finally {
                progress.end();
                try {
                    Runtime.getRuntime().removeShutdownHook(hook);
                } catch (IllegalStateException e) {
                    // shutting down: the hook closes the file
                }
            }
        }
        SweepReport.Data data = SweepReport.Data.read(csv, parameters, criteria);
        new SweepReport(sweep, data, executor.description(), options).write(options.out());
        int passed = (int) data.rows().stream().filter(r -> r.status().equals("pass")).count();
        int errors = (int) data.rows().stream().filter(r -> r.status().equals("error")).count();
        return new Summary(
                variants.size(), todo.size(), variants.size() - todo.size(), passed, errors);
    }
}
