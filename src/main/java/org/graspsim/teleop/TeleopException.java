package org.graspsim.teleop;

import org.graspsim.core.GraspsimException;

/** Teleoperation stopped because its glove failed (it went away, timed out, sent garbage). */
public class TeleopException extends GraspsimException {
    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message what failed and why
     * @param cause the glove's exception
     */
    public TeleopException(String message, Throwable cause) {
        super(message, cause);
    }

    /** The glove or its line, not the program, is at fault (exit code 2). */
    @Override
    public boolean isUserError() {
        return true;
    }
}
