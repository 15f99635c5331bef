package org.graspsim.hw;

import java.io.IOException;
import java.time.Duration;

/** A {@link ByteLink} over a native serial or TCP handle; the base of SerialPort and TcpLink. */
abstract class NativeByteLink implements ByteLink {
    private final NativeHandle handle;
    private final String name;

    /**
     * Wraps an open native handle; this link owns it.
     *
     * @param handle the handle from NativeBridge
     * @param name the device path or host:port, for messages
     */
    NativeByteLink(long handle, String name) {
        this.handle = new NativeHandle(handle, name);
        this.name = name;
    }

    @Override
    public final int read(byte[] buf, int off, int len, Duration timeout) throws IOException {
        return handle.read(buf, off, len, timeout);
    }

    @Override
    public final void write(byte[] data, int off, int len, Duration timeout) throws IOException {
        handle.write(data, off, len, timeout);
    }

    @Override
    public final String name() {
        return name;
    }

    @Override
    public final void close() throws IOException {
        handle.close();
    }
}
