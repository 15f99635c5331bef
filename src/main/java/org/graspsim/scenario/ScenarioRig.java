package org.graspsim.scenario;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.graspsim.robot.Robot;

/**
 * Where a scenario runs: the robots whose joints it drives, stepped one fixed step at a time
 * from the calling thread, and — on the simulator — the bodies the criteria read.
 */
public interface ScenarioRig extends AutoCloseable {
    /**
     * What runs the scenario, for reports.
     *
     * @return e.g. "simulator (worlds/grasp-lift.xml, 1/500 s, 80 iterations)"
     */
    String description();

    /**
     * The robots, in the scenario's order.
     *
     * @return the robots
     */
    List<Robot> robots();

    /**
     * The step length.
     *
     * @return s
     */
    double timestep();

    /** Runs one step; afterwards the robots publish that step's values. */
    void step();

    /**
     * The bodies, where there are any.
     *
     * @return the probe on the simulator, empty on the mock
     */
    Optional<BodyProbe> bodies();

    /**
     * The names of the robots' bodies (hand and arm links), for "touches no robot body".
     *
     * @return body names (empty on the mock)
     */
    Set<String> robotBodies();

    /** Releases the robots (and completes a recording). */
    @Override
    void close();

    /**
     * The scenario's world on the simulator, at the scenario's step length and iterations.
     *
     * @param scenario the scenario
     * @param record a log file to record every {@code every}-th step into, if wanted
     * @param every record every Nth step (&ge; 1)
     * @return the rig at time 0
     * @throws org.graspsim.core.InputException if the world or a robot root is broken
     */
    static ScenarioRig simulated(Scenario scenario, Optional<Path> record, int every) {
        return new SimulatedScenarioRig(scenario, record, every);
    }

    /**
     * The mock robot with the joints (names and ranges) the scenario's robots have in its world.
     *
     * @param scenario the scenario
     * @return the rig at time 0
     * @throws org.graspsim.core.InputException if the world or a robot root is broken
     */
    static ScenarioRig mock(Scenario scenario) {
        return new MockScenarioRig(scenario);
    }
}
