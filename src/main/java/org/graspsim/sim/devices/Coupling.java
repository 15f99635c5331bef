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
}
