/** The {@link org.graspsim.robot.Robot} interface over the hand's CAN link (SRSIM-CAN v1). */
package org.graspsim.robot.real;
