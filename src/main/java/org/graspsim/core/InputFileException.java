package org.graspsim.core;

import java.util.List;
import java.util.stream.Collectors;

/**
 * All the errors found in an input file (a world, a prototype library, a mesh), reported at once.
 * Each is {@code file:line:column: message}.
 */
public class InputFileException extends InputException {
    private static final long serialVersionUID = 1L;

    /** The problems, in the order found; never empty. */
    private final transient List<Problem> problems;

    /**
     * Creates the exception.
     *
     * @param problems the errors, at least one
     */
    public InputFileException(List<Problem> problems) {
        super(format(problems));
        if (problems.isEmpty()) {
            throw new IllegalArgumentException("an InputFileException needs at least one problem");
        }
        this.problems = List.copyOf(problems);
    }

    /**
     * Creates the exception for a single problem.
     *
     * @param where where
     * @param message what was wrong and what would be valid
     */
    public InputFileException(SourceLocation where, String message) {
        this(List.of(new Problem(where, message)));
    }

    /**
     * Returns the problems.
     *
     * @return the problems, in the order found, at least one
     */
    public List<Problem> problems() {
        return problems;
    }

    private static String format(List<Problem> problems) {
        return problems.stream().map(Problem::toString).collect(Collectors.joining("\n"));
    }
}
