package org.graspsim.sim;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.graspsim.physics.Contact;
import org.graspsim.physics.PhysicsBody;

/**
 * The state of a running simulation at one instant, for viewers and control panels on other
 * threads: immutable, in graspsim's own types (no physics-engine objects).
 *
 * @param time simulated time, s
 * @param steps internal steps taken
 * @param timestep the internal timestep, s
 * @param iterations constraint solver iterations per step
 * @param status how the runner runs: running or paused, real time or not, and its measured speed
 * @param bodies every body, in creation order
 * @param contacts every contact point of the last step
 * @param failure the message of the exception that stopped the simulation, if one did
 * @param readouts short texts of the devices that show a value in the status line (a {@code
 *     graspquality} sensor's force closure and epsilon), in the order added to the simulator
 *     ({@link Simulator#addReadout})
 */
public record SceneSnapshot(
        double time,
        long steps,
        double timestep,
        int iterations,
        Status status,
        List<SceneBody> bodies,
        List<ContactPoint> contacts,
        Optional<String> failure,
        List<String> readouts) {
    /** Copies the lists. */
    public SceneSnapshot {
        bodies = List.copyOf(bodies);
        contacts = List.copyOf(contacts);
        readouts = List.copyOf(readouts);
    }

    /**
     * A snapshot without readouts.
     *
     * @param time simulated time, s
     * @param steps internal steps taken
     * @param timestep the internal timestep, s
     * @param iterations constraint solver iterations per step
     * @param status how the runner runs
     * @param bodies every body
     * @param contacts every contact point of the last step
     * @param failure the failure message, if any
     */
    public SceneSnapshot(
            double time,
            long steps,
            double timestep,
            int iterations,
            Status status,
            List<SceneBody> bodies,
            List<ContactPoint> contacts,
            Optional<String> failure) {
        this(time, steps, timestep, iterations, status, bodies, contacts, failure, List.of());
    }

    /**
     * How the runner runs and how fast.
     *
     * @param running whether time advances (false: paused or stopped by a failure)
     * @param realTime whether steps are paced to the wall clock (false: as fast as possible)
     * @param realTimeFactor simulated seconds per wall-clock second, measured over the last quarter
     *     second (0 before the first measurement or while paused)
     * @param stepsPerSecond internal steps per wall-clock second, measured likewise
     */
    public record Status(
            boolean running, boolean realTime, double realTimeFactor, double stepsPerSecond) {
        /** Paused, real time, nothing measured. */
        public static final Status IDLE = new Status(false, true, 0, 0);
    }

    /**
     * Captures a simulator's current state. Call it on the thread that owns the simulator.
     *
     * @param sim the simulator (not mutated)
     * @param status the runner's status to record
     * @param failure the failure message, if the simulation stopped on one
     * @return the snapshot
     */
    public static SceneSnapshot capture(Simulator sim, Status status, Optional<String> failure) {
        List<SceneBody> bodies = new ArrayList<>(sim.physics().bodies().size());
        for (PhysicsBody b : sim.physics().bodies().values()) {
            bodies.add(
                    new SceneBody(
                            b.name(),
                            b.plan().prototype().name(),
                            b.pose(),
                            b.prototypePose(),
                            b.isStatic(),
                            !b.isStatic() && !b.isKinematic(),
                            b.deformedMesh()));
        }
        double dt = sim.timestep();
        List<ContactPoint> contacts = new ArrayList<>();
        for (Contact c : sim.physics().contacts()) {
            contacts.add(
                    new ContactPoint(
                            c.bodyA(),
                            c.bodyB(),
                            c.positionOnA().plus(c.positionOnB()).times(0.5),
                            c.normalOnB(),
                            c.impulse(),
                            c.impulse() / dt));
        }
        return new SceneSnapshot(
                sim.time(),
                sim.steps(),
                dt,
                sim.iterations(),
                status,
                bodies,
                contacts,
                failure,
                sim.readouts());
    }

    /**
     * A body by full name.
     *
     * @param name e.g. {@code cube}
     * @return the body, if in the snapshot
     */
    public Optional<SceneBody> body(String name) {
        return bodies.stream().filter(b -> b.name().equals(name)).findFirst();
    }
}
