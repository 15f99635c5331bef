package org.graspsim.experiment;

import org.graspsim.robot.Robot;
import org.graspsim.robot.mock.MockRobot;
import org.graspsim.sim.devices.SimulatedWorld;

/**
 * A {@link Robot} together with the means to advance its clock step by step from the calling
 * thread, so that an experiment written against the Robot interface runs headless, as fast as
 * possible and reproducibly on the simulator and on the mock alike.
 */
public interface Rig {
    /**
     * The robot.
     *
     * @return the robot; targets written to it take effect at the next step
     */
    Robot robot();

    /**
     * The length of one step.
     *
     * @return s
     */
    double timestep();

    /**
     * Runs steps; after each, the robot's published values are those of that step.
     *
     * @param steps how many (&ge; 0)
     */
    void advance(int steps);

    /**
     * A rig over a simulated world: the robot below {@code root}, stepped by the simulator.
     *
     * @param world the world, not stepped by any other thread
     * @param root the robot root, e.g. "hand"
     * @return the rig
     */
    static Rig simulated(SimulatedWorld world, String root) {
        return new SimulatedRig(world, root);
    }

    /**
     * A rig over the mock robot, advanced by fixed steps (its own clock thread not started).
     *
     * @param mock the mock
     * @param timestep s (&gt; 0)
     * @return the rig
     */
    static Rig mock(MockRobot mock, double timestep) {
        return new MockRig(mock, timestep);
    }
}
