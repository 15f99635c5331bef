package org.graspsim.robot.sim;

import java.util.Optional;
import java.util.concurrent.atomic.AtomicReference;
import org.graspsim.core.Checks;
import org.graspsim.sim.Simulator;

/**
 * Runs a simulator on its own thread, paced against the wall clock: at {@code speed} simulated
 * seconds per wall second (1 = real time), or as fast as possible. The thread owns the
 * simulator while it runs; other threads talk to the world only through a robot's mailbox and
 * snapshots (see {@link SimulatedRobot}).
 *
 * <p>Pacing: each wake runs the whole internal steps that are due, at most {@link
 * #MAX_STEPS_PER_WAKE}; when the simulation cannot keep up, the backlog is dropped instead of
 * being caught up later, so simulated time then runs slower than asked.
 */
public final class SimulationRunner implements AutoCloseable {
    /** The most internal steps run in one wake before the thread looks at the clock again. */
    public static final int MAX_STEPS_PER_WAKE = 50;

    private final Simulator sim;
    private final double speed;
    private final Thread thread;
    private final AtomicReference<RuntimeException> failure = new AtomicReference<>();
    private volatile boolean running = true;

    private SimulationRunner(Simulator sim, double speed) {
        this.sim = sim;
        this.speed = speed;
        this.thread = new Thread(this::loop, "simulation");
        thread.setDaemon(true);
    }

    /**
     * Starts the thread.
     *
     * @param sim the simulator; no other thread may step it from now on
     * @param speed simulated seconds per wall second (&gt; 0), {@link Double#POSITIVE_INFINITY}
     *     for as fast as possible
     * @return the running runner
     */
    public static SimulationRunner start(Simulator sim, double speed) {
        Checks.positive(speed, "speed");
        SimulationRunner r = new SimulationRunner(sim, speed);
        r.thread.start();
        return r;
    }

    private void loop() {
        try {
            long wallStart = System.nanoTime();
            double simStart = sim.time();
            while (running) {
                int due = MAX_STEPS_PER_WAKE;
                if (!Double.isInfinite(speed)) {
                    double want = simStart + (System.nanoTime() - wallStart) / 1e9 * speed;
                    double behind = (want - sim.time()) / sim.timestep();
                    if (behind > MAX_STEPS_PER_WAKE) { // cannot keep up: drop the backlog
                        wallStart = System.nanoTime();
                        simStart = sim.time();
                    }
                    due = (int) Math.min(MAX_STEPS_PER_WAKE, Math.floor(behind + 1e-9));
                }
                for (int i = 0; i < due && running; i++) {
                    sim.singleStep();
                }
                if (due <= 0) {
                    Thread.sleep(1);
                } else if (Double.isInfinite(speed)) {
                    Thread.yield();
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException e) {
            failure.set(e);
        }
    }

    /**
     * Why the thread stopped by itself (e.g. the simulation diverged).
     *
     * @return the exception, or empty while it runs or after a normal stop
     */
    public Optional<RuntimeException> failure() {
        return Optional.ofNullable(failure.get());
    }

    /**
     * Tells whether the thread still steps.
     *
     * @return true while running
     */
    public boolean isRunning() {
        return thread.isAlive();
    }

    /** Stops the thread and waits for it; the simulator may then be used by the caller. */
    @Override
    public void close() {
        running = false;
        try {
            thread.join(5000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
