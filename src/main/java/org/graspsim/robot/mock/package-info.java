/** A simple first-order robot model for testing control programs. */
package org.graspsim.robot.mock;
