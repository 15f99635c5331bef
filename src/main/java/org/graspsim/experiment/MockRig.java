package org.graspsim.experiment;

import org.graspsim.core.Checks;
import org.graspsim.robot.Robot;
import org.graspsim.robot.mock.MockRobot;

/** {@link Rig} over the mock robot. */
final class MockRig implements Rig {
    private final MockRobot mock;
    private final double timestep;

    MockRig(MockRobot mock, double timestep) {
        this.mock = mock;
        this.timestep = Checks.positive(timestep, "timestep");
    }

    @Override
    public Robot robot() {
        return mock;
    }

    @Override
    public double timestep() {
        return timestep;
    }

    @Override
    public void advance(int steps) {
        for (int i = 0; i < steps; i++) {
            mock.advance(timestep);
        }
    }
}
