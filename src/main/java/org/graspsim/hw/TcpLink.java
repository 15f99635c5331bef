package org.graspsim.hw;

import java.io.IOException;
import java.time.Duration;
import java.util.Objects;

/** A TCP connection (TCP_NODELAY) through the native library, used by the socketcand transport. */
public final class TcpLink extends NativeByteLink {
    private TcpLink(long handle, String name) {
        super(handle, name);
    }

    /**
     * Connects to host:port.
     *
     * @param host a name or address
     * @param port 1..65535
     * @param timeout longest wait for the connection
     * @return the connection
     * @throws NativeIOException e.g. "connect 127.0.0.1:1: Connection refused (errno 111)"
     */
    public static TcpLink connect(String host, int port, Duration timeout) throws IOException {
        Objects.requireNonNull(host, "host");
        NativeLibrary.load();
        long h = NativeBridge.tcpConnect(host, port, NativeHandle.millis(timeout));
        return new TcpLink(h, host + ":" + port);
    }
}
