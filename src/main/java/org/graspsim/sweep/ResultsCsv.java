package org.graspsim.sweep;

import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.graspsim.core.InputException;

/**
 * {@code results.csv} of a sweep: one row per variant ({@code variant,target,repetition}, the
 * varied parameters (first the {@code engine}'s name when it varies), every criterion, {@code
 * pass}, {@code wall_s}, {@code worker}, {@code timeline_sha256}, {@code changes}, {@code error}),
 * appended as each variant finishes. A row is written with one write and flushed; {@link #close()}
 * waits for a row being written, so an interrupted sweep leaves complete rows only, and a cut-off
 * last line is dropped on resume.
 */
public final class ResultsCsv implements AutoCloseable {
    /** The columns before the parameters. */
    static final List<String> LEADING = List.of("variant", "target", "repetition");

    /** The columns after the criteria. */
    static final List<String> TRAILING =
            List.of("pass", "wall_s", "worker", "timeline_sha256", "changes", "error");

    private final Path file;
    private final List<String> parameters;
    private final List<String> criteria;
    private Writer out;

    private ResultsCsv(Path file, List<String> parameters, List<String> criteria, Writer out) {
        this.file = file;
        this.parameters = List.copyOf(parameters);
        this.criteria = List.copyOf(criteria);
        this.out = out;
    }

    /**
     * The header.
     *
     * @param parameters the parameter columns
     * @param criteria the criteria columns
     * @return the column names
     */
    public static List<String> header(List<String> parameters, List<String> criteria) {
        List<String> h = new ArrayList<>(LEADING);
        h.addAll(parameters);
        h.addAll(criteria);
        h.addAll(TRAILING);
        return h;
    }

    /**
     * Opens results.csv for appending: writes the header into a new file, or checks an existing
     * file's header and cuts off a last line without its line break.
     *
     * @param file results.csv
     * @param parameters the parameter columns
     * @param criteria the criteria columns
     * @return the writer
     * @throws InputException if the existing file has other columns
     */
    public static ResultsCsv open(Path file, List<String> parameters, List<String> criteria) {
        List<String> header = header(parameters, criteria);
        try {
            if (Files.exists(file)) {
                String text = Files.readString(file, StandardCharsets.UTF_8);
                int end = text.lastIndexOf('\n') + 1;
                if (end < text.length()) {
                    Files.writeString(file, text.substring(0, end), StandardCharsets.UTF_8);
                }
                List<String> lines = text.substring(0, end).lines().toList();
                if (lines.isEmpty()) {
                    Files.writeString(file, line(header), StandardCharsets.UTF_8);
                } else if (!parse(lines.get(0)).equals(header)) {
                    throw new InputException(
                            file
                                    + ": its columns are not this sweep's (it was"
                                    + " written by another sweep file or another version of it);"
                                    + " expected "
                                    + header
                                    + "; give another --out");
                }
            } else {
                Files.createDirectories(file.toAbsolutePath().getParent());
                Files.writeString(file, line(header), StandardCharsets.UTF_8);
            }
            Writer w =
                    Files.newBufferedWriter(
                            file, StandardCharsets.UTF_8, StandardOpenOption.APPEND);
            return new ResultsCsv(file, parameters, criteria, w);
        } catch (IOException e) {
            throw new InputException("cannot write " + file + ": " + e.getMessage(), e);
        }
    }

    /**
     * Appends a variant's row and flushes it.
     *
     * @param v the variant
     * @param r its result
     */
    public synchronized void append(Variant v, VariantResult r) {
        if (out == null) {
            return;
        }
        List<String> cells = new ArrayList<>();
        cells.add(Integer.toString(v.index()));
        cells.add(v.label());
        cells.add(Integer.toString(v.repetition()));
        for (String p : parameters) {
            if (p.equals(SweepFile.ENGINE)) {
                cells.add(v.engineName());
                continue;
            }
            Double d = v.parameters().get(p);
            cells.add(d == null ? "" : Change.valueText(d));
        }
        for (String c : criteria) {
            Double d = r.criteria().get(c);
            cells.add(d == null || d.isNaN() ? "" : Double.toString(d));
        }
        cells.add(!r.error().isEmpty() ? "error" : r.passed() ? "pass" : "fail");
        cells.add(String.format(Locale.ROOT, "%.3f", r.wallSeconds()));
        cells.add(r.worker());
        cells.add(r.timelineSha256());
        cells.add(v.changes().toString());
        cells.add(r.error());
        try {
            out.write(line(cells));
            out.flush();
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(
                    "cannot write " + file + ": " + e.getMessage(), e);
        }
    }

    /** Finishes the row being written and closes the file; later rows are dropped. */
    @Override
    public synchronized void close() {
        if (out != null) {
            try {
                out.close();
            } catch (IOException e) {
                throw new java.io.UncheckedIOException("cannot close " + file, e);
            } finally {
                out = null;
            }
        }
    }

    /**
     * Reads the rows of a results.csv (not the header).
     *
     * @param file the file
     * @return the rows, each a list of cells; a last line without its line break is left out
     * @throws InputException if it cannot be read
     */
    public static List<List<String>> rows(Path file) {
        try {
            String text = Files.readString(file, StandardCharsets.UTF_8);
            String complete = text.substring(0, text.lastIndexOf('\n') + 1);
            List<List<String>> out = new ArrayList<>();
            List<String> lines = complete.lines().toList();
            for (int i = 1; i < lines.size(); i++) {
                out.add(parse(lines.get(i)));
            }
            return out;
        } catch (IOException e) {
            throw new InputException("cannot read " + file + ": " + e.getMessage(), e);
        }
    }

    static String line(List<String> cells) {
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < cells.size(); i++) {
            String s = cells.get(i);
            if (s.contains(",") || s.contains("\"") || s.contains("\n") || s.contains("\r")) {
                s = "\"" + s.replace("\"", "\"\"").replace("\r", " ").replace("\n", " ") + "\"";
            }
            b.append(i == 0 ? "" : ",").append(s);
        }
        return b.append('\n').toString();
    }

    /**
     * Splits one CSV line (RFC 4180 quotes).
     *
     * @param line the line without its break
     * @return the cells
     */
    static List<String> parse(String line) {
        List<String> cells = new ArrayList<>();
        StringBuilder cell = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char c = line.charAt(i);
            if (quoted) {
                if (c == '"' && i + 1 < line.length() && line.charAt(i + 1) == '"') {
                    cell.append('"');
                    i++;
                } else if (c == '"') {
                    quoted = false;
                } else {
                    cell.append(c);
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == ',') {
                cells.add(cell.toString());
                cell.setLength(0);
            } else {
                cell.append(c);
            }
        }
        cells.add(cell.toString());
        return cells;
    }
}
