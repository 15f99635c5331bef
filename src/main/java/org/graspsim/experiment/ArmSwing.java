package org.graspsim.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.graspsim.robot.Joint;
import org.graspsim.robot.sim.SimulatedRobot;
import org.graspsim.sim.devices.SimulatedWorld;
import org.graspsim.world.PhysicsEngine;

/**
 * One arm swing of thesis 7.1.2: every joint at 0°; at 0.5 s the arm's S2 is commanded to −10°,
 * 1.5 s later to +10° (its kinematic motor follows a trapezoidal profile); the error of FFJ3,
 * |angle − target|, is recorded from the start of the swing on.
 */
final class ArmSwing {
    /** When S2 starts towards −10°, s. */
    static final double FIRST_MOVE = 0.5;
    /** When S2 starts towards +10°, s. */
    static final double SECOND_MOVE = 2.0;
    /** How long each run lasts: the second move ends at about 2.84 s, s. */
    static final double DURATION = 3.5;
    /** The swing's amplitude, deg. */
    static final double AMPLITUDE = 10;

    private ArmSwing() {}

    /**
     * The result of one run.
     *
     * @param time s, one sample per step from {@link #FIRST_MOVE} on
     * @param error the FFJ3 error, deg
     */
    record Trace(double[] time, double[] error) {
        /**
         * The largest error.
         *
         * @return deg
         */
        double maxError() {
            double m = 0;
            for (double e : error) {
                m = Math.max(m, e);
            }
            return m;
        }

        /**
         * When the largest error occurred.
         *
         * @return s
         */
        double maxErrorTime() {
            int best = 0;
            for (int i = 0; i < error.length; i++) {
                if (error[i] > error[best]) {
                    best = i;
                }
            }
            return time[best];
        }
    }

    /**
     * Runs one swing in a fresh world.
     *
     * @param world the world file (with an arm root "arm" that has S2 and a hand root "hand"
     *     that has FFJ3)
     * @param settings the steps per second and iterations
     * @param engine the physics engine
     * @return the trace
     */
    static Trace run(Path world, SimSettings settings, PhysicsEngine engine) {
        SimulatedWorld w = settings.load(world, engine);
        SimulatedRobot arm = SimulatedRobot.attach(w, "arm");
        SimulatedRobot hand = SimulatedRobot.attach(w, "hand");
        Joint s2 = arm.requireJoint("S2");
        Joint ffj3 = hand.requireJoint("FFJ3");
        double dt = settings.timestep();
        int steps = StepResponse.steps(DURATION, dt);
        List<double[]> samples = new ArrayList<>();
        boolean first = false;
        boolean second = false;
        for (int i = 0; i < steps; i++) {
            double now = w.simulator().time();
            if (!first && now >= FIRST_MOVE - 1e-9) {
                s2.target().set(-AMPLITUDE);
                first = true;
            }
            if (!second && now >= SECOND_MOVE - 1e-9) {
                s2.target().set(AMPLITUDE);
                second = true;
            }
            w.simulator().singleStep();
            if (first) {
                samples.add(new double[] {hand.time(),
                    Math.abs(ffj3.angle().value() - ffj3.target().value())});
            }
        }
        arm.close();
        hand.close();
        double[] t = new double[samples.size()];
        double[] e = new double[samples.size()];
        for (int i = 0; i < t.length; i++) {
            t[i] = samples.get(i)[0];
            e[i] = samples.get(i)[1];
        }
        return new Trace(t, e);
    }
}
