package org.graspsim.sim;

import org.graspsim.core.GraspsimException;

/**
 * The simulation blew up: a body's state is no longer finite, or it left the allowed region.
 * The message names the body and the simulated time.
 */
public class SimulationDivergedException extends GraspsimException {
    private static final long serialVersionUID = 1L;
    private final String body;
    private final double time;

    /**
     * Creates the exception.
     *
     * @param body the body's full name
     * @param time the simulated time, s
     * @param detail what was seen
     */
    public SimulationDivergedException(String body, double time, String detail) {
        super(String.format(java.util.Locale.ROOT,
                "simulation diverged at t = %.4f s: body '%s' %s; try a smaller timestep or more"
                        + " solver iterations", time, body, detail));
        this.body = body;
        this.time = time;
    }

    /**
     * The body that diverged.
     *
     * @return its full name
     */
    public String body() {
        return body;
    }

    /**
     * When.
     *
     * @return simulated time, s
     */
    public double time() {
        return time;
    }

    @Override
    public boolean isUserError() {
        return true;
    }
}
