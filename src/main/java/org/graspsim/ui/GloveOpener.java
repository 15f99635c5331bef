package org.graspsim.ui;

import java.io.IOException;
import org.graspsim.hw.glove.CyberGlove;
import org.graspsim.teleop.GloveSource;

/** Opens the glove named in the panel's device field (a CyberGlove; tests give a fake). */
@FunctionalInterface
public interface GloveOpener {
    /** An open glove: samples, and a close that releases the device. */
    interface OpenGlove extends GloveSource, AutoCloseable {
        @Override
        void close() throws IOException;
    }

    /**
     * Opens a glove.
     *
     * @param device e.g. /dev/ttyUSB0
     * @return the open glove; the caller closes it
     * @throws IOException if it cannot be opened (the message names the device and the reason)
     */
    OpenGlove open(String device) throws IOException;

    /**
     * A CyberGlove on a serial device, polled.
     *
     * @param baud 115200 (current boxes) or 38400 (older)
     * @return the opener
     */
    static GloveOpener cyberGlove(int baud) {
        return device -> {
            CyberGlove g = CyberGlove.open(device, baud, CyberGlove.Settings.defaults());
            return new OpenGlove() {
                @Override
                public org.graspsim.hw.glove.GloveSample next() throws IOException {
                    return g.poll();
                }

                @Override
                public void close() throws IOException {
                    g.close();
                }
            };
        };
    }
}
