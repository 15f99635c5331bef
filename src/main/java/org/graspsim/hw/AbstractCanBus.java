package org.graspsim.hw;

import java.io.IOException;
import java.util.concurrent.atomic.AtomicBoolean;

/** The spec and the closed state shared by every {@link CanBus} transport. */
abstract class AbstractCanBus implements CanBus {
    private final String spec;
    private final AtomicBoolean closed = new AtomicBoolean();

    AbstractCanBus(String spec) {
        this.spec = spec;
    }

    /**
     * Fails once the bus is closed.
     *
     * @throws IOException "SPEC is closed"
     */
    final void checkOpen() throws IOException {
        if (closed.get()) {
            throw new IOException(spec + " is closed");
        }
    }

    @Override
    public final String spec() {
        return spec;
    }

    @Override
    public final void close() throws IOException {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        closeTransport();
    }

    /**
     * Releases the transport; called once, by the first {@link #close()}.
     *
     * @throws IOException if releasing fails
     */
    abstract void closeTransport() throws IOException;
}
