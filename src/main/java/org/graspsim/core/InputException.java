package org.graspsim.core;

/** A problem with what the user gave: a file, an argument, a device name. Exit code 2. */
public class InputException extends GraspsimException {
    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message what was wrong, where, and what would be valid
     */
    public InputException(String message) {
        super(message);
    }

    /**
     * Creates the exception with a cause.
     *
     * @param message what was wrong, where, and what would be valid
     * @param cause the underlying exception
     */
    public InputException(String message, Throwable cause) {
        super(message, cause);
    }

    @Override
    public boolean isUserError() {
        return true;
    }
}
