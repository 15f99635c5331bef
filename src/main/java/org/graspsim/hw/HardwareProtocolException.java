package org.graspsim.hw;

import java.io.IOException;

/** A device sent bytes or frames that its protocol does not allow (garbage, wrong framing). */
public class HardwareProtocolException extends IOException {
    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message what was received, from which device, and what was expected
     */
    public HardwareProtocolException(String message) {
        super(message);
    }
}
