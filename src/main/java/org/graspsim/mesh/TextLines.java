package org.graspsim.mesh;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.graspsim.core.InputFileException;
import org.graspsim.core.SourceLocation;

/**
 * A text file split into lines. Bytes are read as ISO-8859-1, so any byte sequence decodes (the
 * formats are ASCII; stray Latin-1 or UTF-8 in comments must not break a load). Line ends may be
 * LF, CRLF or CR.
 */
final class TextLines {
    private final Path file;
    private final String text;
    private final int[] starts;
    private final int[] ends;

    private TextLines(Path file, String text) {
        this.file = file;
        this.text = text;
        List<int[]> spans = new ArrayList<>();
        int start = 0;
        int i = 0;
        while (i < text.length()) {
            char c = text.charAt(i);
            if (c == '\n' || c == '\r') {
                spans.add(new int[] {start, i});
                i += c == '\r' && i + 1 < text.length() && text.charAt(i + 1) == '\n' ? 2 : 1;
                start = i;
            } else {
                i++;
            }
        }
        if (start < text.length()) {
            spans.add(new int[] {start, text.length()});
        }
        starts = new int[spans.size()];
        ends = new int[spans.size()];
        for (int k = 0; k < spans.size(); k++) {
            starts[k] = spans.get(k)[0];
            ends[k] = spans.get(k)[1];
        }
    }

    /**
     * Reads a file.
     *
     * @param file the file
     * @return its lines
     * @throws InputFileException if it cannot be read
     */
    static TextLines read(Path file) {
        return new TextLines(file, readText(file));
    }

    /** Reads a whole file as ISO-8859-1 text, failing with a user error. */
    static String readText(Path file) {
        try {
            return new String(Files.readAllBytes(file), StandardCharsets.ISO_8859_1);
        } catch (NoSuchFileException e) {
            throw new InputFileException(SourceLocation.of(file), "mesh file not found");
        } catch (IOException e) {
            throw new InputFileException(SourceLocation.of(file), "cannot read mesh file: " + e);
        }
    }

    Path file() {
        return file;
    }

    /** The number of lines. */
    int count() {
        return starts.length;
    }

    /**
     * A line without its terminator.
     *
     * @param number 1-based line number
     * @return the text
     */
    String line(int number) {
        return text.substring(starts[number - 1], ends[number - 1]);
    }

    /** A location on a line. */
    SourceLocation at(int number) {
        return new SourceLocation(file, number, 0);
    }

    /** An error on a line. */
    InputFileException error(int number, String message) {
        return new InputFileException(at(number), message);
    }

    /**
     * Splits on whitespace.
     *
     * @param s the text
     * @return the non-empty tokens
     */
    static String[] tokens(String s) {
        List<String> out = new ArrayList<>(8);
        int i = 0;
        int n = s.length();
        while (i < n) {
            while (i < n && s.charAt(i) <= ' ') {
                i++;
            }
            int start = i;
            while (i < n && s.charAt(i) > ' ') {
                i++;
            }
            if (i > start) {
                out.add(s.substring(start, i));
            }
        }
        return out.toArray(new String[0]);
    }

    /**
     * Cuts a '#' comment off.
     *
     * @param s a line
     * @return the text before the first '#'
     */
    static String uncomment(String s) {
        int hash = s.indexOf('#');
        return hash < 0 ? s : s.substring(0, hash);
    }
}
