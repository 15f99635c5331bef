/** Control programs written only against {@link org.graspsim.robot.Robot}. */
package org.graspsim.robot.examples;
