/**
 * Outputs of a run that outlive it: XML logs written as the simulation runs (StAX, flushed every
 * step, readable to the last complete step after a crash) and read back for {@code log info},
 * {@code log csv} and replay; state files (the complete physical state, for bit-identical
 * continuation) and the {@code --report} of every body, joint and device.
 *
 * <p>Units: positions in cm, angles in degrees (quaternions unitless), time in seconds.
 */
package org.graspsim.record;
