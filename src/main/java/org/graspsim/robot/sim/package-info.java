/** The {@link org.graspsim.robot.Robot} interface over a simulated world, and a paced runner. */
package org.graspsim.robot.sim;
