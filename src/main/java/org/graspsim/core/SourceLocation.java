package org.graspsim.core;

import java.nio.file.Path;

/**
 * A place in an input file: the file and a 1-based line and column (0 when unknown).
 *
 * @param file the file, as the user named it or as resolved from the file that included it
 * @param line 1-based line, 0 if unknown
 * @param column 1-based column, 0 if unknown
 */
public record SourceLocation(Path file, int line, int column) {
    /**
     * A location for a whole file.
     *
     * @param file the file
     * @return the location at line 0, column 0
     */
    public static SourceLocation of(Path file) {
        return new SourceLocation(file, 0, 0);
    }

    /** Formats as {@code file:line:column}, leaving out unknown parts. */
    @Override
    public String toString() {
        if (line <= 0) {
            return String.valueOf(file);
        }
        if (column <= 0) {
            return file + ":" + line;
        }
        return file + ":" + line + ":" + column;
    }
}
