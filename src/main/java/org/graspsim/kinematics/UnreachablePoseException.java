package org.graspsim.kinematics;

import org.graspsim.core.InputException;

/** A requested pose lies outside the arm's reach or joint limits (a user error, exit 2). */
public final class UnreachablePoseException extends InputException {
    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message what was out of reach, by how much, and the nearest reachable pose
     */
    public UnreachablePoseException(String message) {
        super(message);
    }
}
