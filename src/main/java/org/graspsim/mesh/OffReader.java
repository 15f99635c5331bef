package org.graspsim.mesh;

import java.nio.file.Path;

/**
 * Reads the Object File Format of the Princeton Shape Benchmark (thesis 4.1.4): a header
 * {@code OFF} (also {@code COFF}, {@code NOFF}, {@code CNOFF}), alone or run together with the
 * counts ({@code OFF8 6 12}, {@code OFF 8 6 12}), then "vertices faces [edges]", one vertex per
 * line (extra values such as colours or normals ignored) and one polygon per line as a count and
 * 0-based indices (colours after the indices ignored). Comments run from '#' to the end of a
 * line; blank lines and anything after the last face are ignored.
 */
final class OffReader {
    private OffReader() {}

    static MeshLoad read(Path file) {
        TextLines text = TextLines.read(file);
        Cursor c = new Cursor(text);
        String[] header = c.next();
        if (header == null) {
            throw text.error(1, "empty file; expected the header 'OFF'");
        }
        int headerLine = c.line;
        String rest = afterKeyword(header[0]);
        if (rest == null) {
            throw text.error(headerLine, "expected the header 'OFF' (or COFF, NOFF), found '"
                    + header[0] + "'");
        }
        String[] counts = countsOf(rest, header);
        int countLine = headerLine;
        if (counts.length == 0) {
            counts = c.next();
            countLine = c.line;
            if (counts == null) {
                throw text.error(text.count(), "file ends after the header; expected the counts"
                        + " 'vertices faces edges'");
            }
        }
        if (counts.length < 2) {
            throw text.error(countLine, "expected the counts 'vertices faces edges', found '"
                    + String.join(" ", counts) + "'");
        }
        int nv = count(text, countLine, counts[0], "vertex count");
        int nf = count(text, countLine, counts[1], "face count");
        if (nv == 0 || nf == 0) {
            throw text.error(countLine, "empty mesh: the header declares " + nv + " vertices and "
                    + nf + " faces; expected at least 3 vertices and 1 face");
        }
        MeshBuilder b = new MeshBuilder(file);
        for (int i = 0; i < nv; i++) {
            String[] t = c.next();
            if (t == null) {
                throw text.error(text.count(), "file ends after " + i + " of " + nv
                        + " vertices declared in line " + countLine + "; expected vertex " + i
                        + " as 'x y z'");
            }
            if (t.length < 3) {
                throw text.error(c.line, "vertex " + i + " needs 3 coordinates 'x y z', found '"
                        + String.join(" ", t) + "'");
            }
            b.vertex(ObjReader.number(text, c.line, t[0]), ObjReader.number(text, c.line, t[1]),
                    ObjReader.number(text, c.line, t[2]));
        }
        int[] poly = new int[16];
        for (int f = 0; f < nf; f++) {
            String[] t = c.next();
            if (t == null) {
                throw text.error(text.count(), "file ends after " + f + " of " + nf
                        + " faces declared in line " + countLine + "; expected face " + f
                        + " as 'n i1 ... in'");
            }
            int n = count(text, c.line, t[0], "face vertex count");
            if (n < 3) {
                throw text.error(c.line, "face " + f + " has " + n
                        + " vertices; expected at least 3");
            }
            if (t.length < n + 1) {
                throw text.error(c.line, "face " + f + " declares " + n + " vertices but lists "
                        + (t.length - 1) + " indices");
            }
            if (poly.length < n) {
                poly = new int[n];
            }
            for (int k = 0; k < n; k++) {
                int v = count(text, c.line, t[k + 1], "vertex index");
                if (v >= nv) {
                    throw text.error(c.line, "vertex index " + v + " in face " + f
                            + " is out of range: valid are 0.." + (nv - 1));
                }
                poly[k] = v;
            }
            for (int k = 1; k + 1 < n; k++) {
                b.triangle(poly[0], poly[k], poly[k + 1], c.line);
            }
        }
        return b.build();
    }

    /** The text after an OFF keyword, or null if the token does not start with one. */
    private static String afterKeyword(String token) {
        for (String k : new String[] {"CNOFF", "NCOFF", "COFF", "NOFF", "OFF"}) {
            if (token.startsWith(k)) {
                return token.substring(k.length());
            }
        }
        return null;
    }

    private static String[] countsOf(String rest, String[] header) {
        int extra = rest.isEmpty() ? 0 : 1;
        String[] out = new String[header.length - 1 + extra];
        if (extra == 1) {
            out[0] = rest;
        }
        System.arraycopy(header, 1, out, extra, header.length - 1);
        return out;
    }

    private static int count(TextLines text, int line, String token, String what) {
        try {
            int v = Integer.parseInt(token);
            if (v >= 0) {
                return v;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw text.error(line, "expected a " + what + " (an integer >= 0), found '" + token + "'");
    }

    /** Walks the non-blank, comment-stripped lines. */
    private static final class Cursor {
        private final TextLines text;
        int line;

        Cursor(TextLines text) {
            this.text = text;
        }

        /** The next line's tokens, or null at the end; {@link #line} is its number. */
        String[] next() {
            while (line < text.count()) {
                line++;
                String[] t = TextLines.tokens(TextLines.uncomment(text.line(line)));
                if (t.length > 0) {
                    return t;
                }
            }
            return null;
        }
    }
}
