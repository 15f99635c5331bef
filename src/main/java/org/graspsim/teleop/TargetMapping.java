package org.graspsim.teleop;

import java.util.List;
import java.util.Map;
import org.graspsim.hw.glove.GloveSample;

/** Turns a raw glove sample into joint targets (degrees), by Shadow joint name. */
public interface TargetMapping {
    /**
     * Maps a sample.
     *
     * @param sample the raw glove sample
     * @return joint name → target in degrees; joints it cannot compute are left out
     */
    Map<String, Double> targets(GloveSample sample);

    /**
     * The joints it can produce targets for.
     *
     * @return Shadow joint names
     */
    List<String> jointNames();
}
