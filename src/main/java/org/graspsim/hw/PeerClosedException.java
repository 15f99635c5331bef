package org.graspsim.hw;

import java.io.IOException;

/** The other end went away: a pty master closed, a TCP peer hung up, a CAN peer detached. */
public class PeerClosedException extends IOException {
    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message which device or connection, e.g. "read /dev/pts/3: peer closed"
     */
    public PeerClosedException(String message) {
        super(message);
    }
}
