package org.graspsim.hw;

import java.io.IOException;
import java.time.Duration;
import java.util.Objects;

/**
 * A serial line (or pseudo-terminal) opened raw 8N1 without flow control, through the native
 * library.
 *
 * <p>Supported rates: 1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, 460800 and
 * 921600 baud; any other rate is refused with an {@link IOException} before the device is
 * touched.
 */
public final class SerialPort implements ByteLink {
    private final NativeHandle handle;
    private final String path;
    private final int baud;

    private SerialPort(NativeHandle handle, String path, int baud) {
        this.handle = handle;
        this.path = path;
        this.baud = baud;
    }

    /**
     * Opens a serial device.
     *
     * @param path the device, e.g. /dev/ttyUSB0 or a pty slave such as /dev/pts/3
     * @param baud the line rate in bit/s
     * @return the open port
     * @throws NativeIOException if the OS refuses, e.g. "open /dev/ttyUSB0: No such file or
     *     directory (errno 2)"
     * @throws IOException if the rate is not supported
     * @throws NativeLibraryException if the native library cannot be loaded
     */
    public static SerialPort open(String path, int baud) throws IOException {
        Objects.requireNonNull(path, "path");
        NativeLibrary.load();
        long h = NativeBridge.serialOpen(path, baud);
        return new SerialPort(new NativeHandle(h, path), path, baud);
    }

    /** @return the device path */
    public String path() {
        return path;
    }

    /** @return the line rate in bit/s */
    public int baud() {
        return baud;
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
        return path;
    }

    @Override
    public void close() throws IOException {
        handle.close();
    }

    @Override
    public String toString() {
        return "SerialPort[" + path + " @ " + baud + " baud]";
    }
}
