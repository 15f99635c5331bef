package org.graspsim.experiment;

import org.graspsim.robot.Robot;
import org.graspsim.robot.sim.SimulatedRobot;
import org.graspsim.sim.devices.SimulatedWorld;

/** {@link Rig} over a simulated world. */
final class SimulatedRig implements Rig {
    private final SimulatedWorld world;
    private final SimulatedRobot robot;

    SimulatedRig(SimulatedWorld world, String root) {
        this.world = world;
        this.robot = SimulatedRobot.attach(world, root);
    }

    @Override
    public Robot robot() {
        return robot;
    }

    @Override
    public double timestep() {
        return world.simulator().timestep();
    }

    @Override
    public void advance(int steps) {
        for (int i = 0; i < steps; i++) {
            world.simulator().singleStep();
        }
    }
}
