package org.graspsim.experiment;

import java.nio.file.Path;
import java.util.Optional;
import org.graspsim.core.InputException;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.robot.Joint;
import org.graspsim.robot.sim.SimulatedRobot;
import org.graspsim.sim.devices.SimulatedWorld;
import org.graspsim.world.PhysicsEngine;

/**
 * One run of thesis 7.1.3: a grasped object is held for a while, with the arm still or with its
 * S2 swinging, and how far it moves relative to the palm is measured (the thesis measured how
 * far it slid down in 6 s). The grasp is the world's own: its initial joint positions and held
 * targets. The object is the body {@link #OBJECT}, the reference the body {@link #PALM}.
 */
final class GraspSlip {
    /** The held object's body name in the world. */
    static final String OBJECT = "object";
    /** The reference body. */
    static final String PALM = "hand/palm";
    /** The arm moves S2 to these angles (deg) at these times (s) when it moves. */
    private static final double[][] ARM_SCHEDULE = {{1.0, -10}, {2.5, 10}, {4.0, -10},
        {5.5, 0}};

    private GraspSlip() {}

    /**
     * The result of one run.
     *
     * @param slide the distance the object's centre of mass moved in the palm's frame, cm
     * @param down the part of it along gravity at the start (positive: down), cm
     * @param held whether the object still touches the hand at the end (false: it fell out)
     */
    record Slide(double slide, double down, boolean held) {}

    /**
     * Whether a world has the arm joint the moving series needs.
     *
     * @param w the world
     * @return true if there is an arm root with S2
     */
    static boolean hasArm(SimulatedWorld w) {
        return w.physics().joint("arm/S2").isPresent();
    }

    /**
     * Runs one hold.
     *
     * @param world the world file
     * @param settings steps per second and iterations
     * @param seconds how long to hold, s
     * @param armMoving whether S2 swings meanwhile
     * @param engine the physics engine
     * @return the slide
     * @throws InputException if the world lacks the object or the palm
     */
    static Slide run(Path world, SimSettings settings, double seconds, boolean armMoving,
            PhysicsEngine engine) {
        SimulatedWorld w = settings.load(world, engine);
        PhysicsBody object = body(w, OBJECT, world);
        PhysicsBody palm = body(w, PALM, world);
        Optional<SimulatedRobot> arm = armMoving ? Optional.of(SimulatedRobot.attach(w, "arm"))
                : Optional.empty();
        Optional<Joint> s2 = arm.map(a -> a.requireJoint("S2"));
        Vec3 start = inPalm(palm, object);
        Vec3 gravity = w.world().config().gravity();
        Vec3 downInPalm = palm.pose().rotation().inverse().rotate(gravity).normalized();
        int steps = StepResponse.steps(seconds, settings.timestep());
        int next = 0;
        for (int i = 0; i < steps; i++) {
            double now = w.simulator().time();
            if (s2.isPresent() && next < ARM_SCHEDULE.length
                    && now >= ARM_SCHEDULE[next][0] - 1e-9) {
                s2.get().target().set(ARM_SCHEDULE[next][1]);
                next++;
            }
            w.simulator().singleStep();
        }
        arm.ifPresent(SimulatedRobot::close);
        Vec3 moved = inPalm(palm, object).minus(start);
        return new Slide(moved.length(), moved.dot(downInPalm), touchesHand(w));
    }

    /** Whether the object touches the hand (its root body or one below it) in the last step. */
    private static boolean touchesHand(SimulatedWorld w) {
        String hand = PALM.substring(0, PALM.indexOf('/'));
        return w.physics().touching(OBJECT, Double.POSITIVE_INFINITY).stream()
                .anyMatch(b -> b.equals(hand) || b.startsWith(hand + "/"));
    }

    private static Vec3 inPalm(PhysicsBody palm, PhysicsBody object) {
        return palm.pose().inverse().transform(object.pose().position());
    }

    private static PhysicsBody body(SimulatedWorld w, String name, Path world) {
        return w.physics().body(name).orElseThrow(() -> new InputException(world
                + ": the grasp-slip experiment needs a body '" + name + "' (the held object is"
                + " the instance 'object', the reference the hand's palm 'hand/palm')"));
    }
}
