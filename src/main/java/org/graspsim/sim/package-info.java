/**
 * The fixed-step simulation loop (thesis 4.2, 4.3): an external time interface that runs whole
 * internal steps, each with the phases physics, sensor update, user hook, controllers and motors.
 */
package org.graspsim.sim;
