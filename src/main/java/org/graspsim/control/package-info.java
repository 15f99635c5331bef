/**
 * Controllers, motor models, motion profiles and joint couplings as pure math (thesis 2.8, 4.2,
 * 6.4), with no physics imports: the {@code physics} package wires them into JBullet.
 *
 * <p>Units follow the world description: joint angles in degrees, velocities in degrees per
 * second, times in seconds, torques in N·m (converted to the simulator's internal g·cm²/s² only
 * in {@link org.graspsim.control.DynamicMotorModel}).
 */
package org.graspsim.control;
