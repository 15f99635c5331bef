package org.graspsim.control;

/** What a {@link TrapezoidalProfile} step did, by the cases of thesis fig. 6.2. */
public enum ProfileCase {
    /** At the target and at rest; nothing to do. */
    AT_TARGET(0),
    /**
     * Case 1: braking now, to stop on the target, or because the target can no longer be reached
     * without overshoot (then the profile brakes at amax, passes the target and comes back), or
     * because the motion points away from the target.
     */
    BRAKE(1),
    /** Case 2: moving on at the current (maximum) velocity until braking must start. */
    CRUISE(2),
    /** Case 3: accelerating, then braking directly; the peak velocity stays below vmax. */
    ACCELERATE_BRAKE(3),
    /** Case 4: accelerating to vmax, to cruise and then brake. */
    ACCELERATE_CRUISE_BRAKE(4);

    private final int thesisCase;

    ProfileCase(int thesisCase) {
        this.thesisCase = thesisCase;
    }

    /**
     * The case number of thesis fig. 6.2.
     *
     * @return 1 to 4, or 0 for {@link #AT_TARGET}
     */
    public int thesisCase() {
        return thesisCase;
    }
}
