package org.graspsim.scenario;

import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.graspsim.core.InputException;
import org.graspsim.robot.Joint;
import org.graspsim.robot.Robot;
import org.graspsim.robot.mock.MockRobot;
import org.graspsim.robot.sim.SimulatedRobot;
import org.graspsim.sim.devices.SimulatedWorld;
import org.graspsim.world.Limit;

/**
 * {@link ScenarioRig} on the mock robot: one {@link MockRobot} with every joint (name and
 * range) of the scenario's robots as the world defines them, its default first-order model,
 * advanced by the scenario's step length. The world is loaded only to read the joints.
 */
final class MockScenarioRig implements ScenarioRig {
    private final MockRobot mock;
    private final double timestep;

    MockScenarioRig(Scenario scenario) {
        SimulatedWorld world = SimulatedWorld.load(scenario.world());
        Map<String, Limit> limits = new LinkedHashMap<>();
        for (String root : scenario.robotRoots()) {
            try (SimulatedRobot r = SimulatedRobot.attach(world, root)) {
                for (Joint j : r.joints()) {
                    if (limits.put(j.name(), j.limits()) != null) {
                        throw new InputException(scenario.file() + ": robots "
                                + scenario.robotRoots() + " both have a joint " + j.name()
                                + "; on the mock every joint name must be unique");
                    }
                }
            }
        }
        this.mock = MockRobot.create(limits, MockRobot.Model.defaults(), Duration.ofSeconds(5));
        this.timestep = scenario.stepLength();
    }

    @Override
    public String description() {
        return "mock robot (" + mock.joints().size() + " joints, first-order model)";
    }

    @Override
    public List<Robot> robots() {
        return List.of(mock);
    }

    @Override
    public double timestep() {
        return timestep;
    }

    @Override
    public void step() {
        mock.advance(timestep);
    }

    @Override
    public Optional<BodyProbe> bodies() {
        return Optional.empty();
    }

    @Override
    public Set<String> robotBodies() {
        return Set.of();
    }

    @Override
    public void close() {
        mock.close();
    }
}
