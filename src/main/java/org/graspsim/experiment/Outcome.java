package org.graspsim.experiment;

import java.util.List;

/** The verdict of a whole experiment run over all its criteria. */
public enum Outcome {
    /** Every criterion passed. */
    PASSED,
    /** At least one criterion failed. */
    FAILED,
    /** No criterion failed, but at least one could not be run. */
    INCOMPLETE;

    /**
     * The outcome of a set of rows.
     *
     * @param rows the measured points
     * @return FAILED if any criterion failed, else INCOMPLETE if any was not run, else PASSED
     */
    public static Outcome of(List<ResultRow> rows) {
        if (rows.stream().anyMatch(r -> r.verdict() == Verdict.FAIL)) {
            return FAILED;
        }
        if (rows.stream().anyMatch(r -> r.verdict() == Verdict.NOT_RUN)) {
            return INCOMPLETE;
        }
        return PASSED;
    }
}
