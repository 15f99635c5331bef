package org.graspsim.core;

import java.util.Objects;

/**
 * One error or warning found in an input file.
 *
 * @param where where it was found
 * @param message what was found and what would be valid
 */
public record Problem(SourceLocation where, String message) {
    /** Checks the components. */
    public Problem {
        Objects.requireNonNull(where, "where");
        Objects.requireNonNull(message, "message");
    }

    /** Formats as {@code file:line:column: message}. */
    @Override
    public String toString() {
        return where + ": " + message;
    }
}
