package org.graspsim.hw;

import java.io.IOException;
import java.time.Duration;
import java.util.Objects;

/** A TCP connection (TCP_NODELAY) through the native library, used by the socketcand transport. */
public final class TcpLink implements ByteLink {
    private final NativeHandle handle;
    private final String name;

    private TcpLink(NativeHandle handle, String name) {
        this.handle = handle;
        this.name = name;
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
        String name = host + ":" + port;
        return new TcpLink(new NativeHandle(h, name), name);
    }

    @Override
    public int read(byte[] buf, int off, int len, Duration timeout) throws IOException {
        return handle.read(buf, off, len, timeout);
    }

    @Override
    public void write(byte[] data, int off, int len, Duration timeout) throws IOException {
        handle.write(data, off, len, timeout);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public void close() throws IOException {
        handle.close();
    }
}
