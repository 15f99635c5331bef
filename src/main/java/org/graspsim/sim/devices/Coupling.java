package org.graspsim.sim.devices;

/** A joint coupling, run at the start of the CONTROL phase, before the controllers. */
public interface Coupling {
    /**
     * The coupling's full name.
     *
     * @return e.g. {@code hand/ff/J0}
     */
    String name();

    /**
     * Updates what the coupling imposes for the next step.
     *
     * @param dt the length of the next step, s (the joints' motion is predicted over it)
     */
    void step(double dt);

    /**
     * The coupling's own state (for snapshots).
     *
     * @return a fresh array, empty if it has none
     */
    default double[] state() {
        return new double[0];
    }

    /**
     * Restores {@link #state()} without acting on anything else.
     *
     * @param state as returned by {@link #state()}
     */
    default void restore(double[] state) {}
}
