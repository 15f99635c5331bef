package org.graspsim.experiment;

/** How one measured point stands against its criterion; the {@code pass} column of results.csv. */
public enum Verdict {
    /** The point has a criterion and meets it. */
    PASS("pass"),
    /** The point has a criterion and misses it. */
    FAIL("fail"),
    /** The point has a criterion but could not be measured (a world file that does not exist). */
    NOT_RUN("not-run"),
    /** The point is reported for comparison only; it has no criterion. */
    NONE("");

    private final String csv;

    Verdict(String csv) {
        this.csv = csv;
    }

    /**
     * The verdict of a comparison.
     *
     * @param ok whether the criterion is met
     * @return {@link #PASS} or {@link #FAIL}
     */
    public static Verdict of(boolean ok) {
        return ok ? PASS : FAIL;
    }

    /**
     * The text in results.csv.
     *
     * @return "pass", "fail", "not-run" or "" (no criterion)
     */
    public String csv() {
        return csv;
    }

    /**
     * Whether the point has a criterion.
     *
     * @return true for everything but {@link #NONE}
     */
    public boolean isCriterion() {
        return this != NONE;
    }
}
