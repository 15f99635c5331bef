package org.graspsim.hw;

import org.graspsim.core.GraspsimException;

/** libgraspsim_native could not be loaded, or its ABI version does not match the Java side. */
public class NativeLibraryException extends GraspsimException {
    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message the places tried and why each failed
     * @param cause the last underlying error, or null
     */
    public NativeLibraryException(String message, Throwable cause) {
        super(message, cause);
    }
}
