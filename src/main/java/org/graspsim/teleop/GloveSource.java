package org.graspsim.teleop;

import java.io.IOException;
import org.graspsim.hw.glove.GloveSample;

/** Where raw glove samples come from: a {@code CyberGlove::poll}, a recording, a test. */
@FunctionalInterface
public interface GloveSource {
    /**
     * Takes one sample.
     *
     * @return the sample
     * @throws IOException if the glove fails
     */
    GloveSample next() throws IOException;
}
