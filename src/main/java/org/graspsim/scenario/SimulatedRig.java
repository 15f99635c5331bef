package org.graspsim.scenario;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.physics.PhysicsWorld;
import org.graspsim.record.Recorder;
import org.graspsim.robot.Robot;
import org.graspsim.robot.sim.SimulatedRobot;
import org.graspsim.sim.SimulatedWorld;

/** {@link Rig} on the simulator. */
final class SimulatedRig implements Rig {
    private final SimulatedWorld world;
    private final Path worldFile;
    private final List<Robot> robots = new ArrayList<>();
    private final Set<String> robotBodies = new HashSet<>();
    private final Optional<Recorder> recorder;
    private final BodyProbe probe;

    SimulatedRig(SimulatedWorld world, List<String> roots, Optional<Path> record, int every) {
        this.world = world;
        this.worldFile = world.world().description().file();
        for (String root : roots) {
            robots.add(SimulatedRobot.attach(world, root));
            world.physics().bodies().keySet().stream()
                    .filter(b -> b.equals(root) || b.startsWith(root + "/"))
                    .forEach(robotBodies::add);
        }
        this.probe = new WorldProbe(world.physics(), world.world().config().gravity());
        this.recorder = record.map(f -> Recorder.start(world, f, worldFile.toString(), every));
    }

    @Override
    public String description() {
        return String.format(
                Locale.ROOT,
                "simulator (%s, %s engine, 1/%.0f s, %d iterations)",
                worldFile,
                world.world().engine().xmlName(),
                1 / world.simulator().timestep(),
                world.simulator().iterations());
    }

    @Override
    public List<Robot> robots() {
        return List.copyOf(robots);
    }

    @Override
    public double timestep() {
        return world.simulator().timestep();
    }

    @Override
    public void step() {
        world.simulator().singleStep();
    }

    @Override
    public Optional<BodyProbe> bodies() {
        return Optional.of(probe);
    }

    @Override
    public Set<String> robotBodies() {
        return Set.copyOf(robotBodies);
    }

    @Override
    public void close() {
        recorder.ifPresent(Recorder::stop);
        robots.forEach(Robot::close);
    }

    /** The probe over the physics world (read on the stepping thread). */
    private record WorldProbe(
            PhysicsWorld physics,
            Vec3 gravity,
            java.util.Map<String, org.graspsim.grasp.GraspProbe> grasps)
            implements BodyProbe {
        WorldProbe(PhysicsWorld physics, Vec3 gravity) {
            this(physics, gravity, new java.util.HashMap<>());
        }

        @Override
        public org.graspsim.grasp.GraspQuality grasp(String name) {
            org.graspsim.grasp.GraspProbe g =
                    grasps.computeIfAbsent(
                            name,
                            n ->
                                    org.graspsim.grasp.GraspProbe.of(
                                            physics, n, "scenario criterion"));
            return new org.graspsim.grasp.GraspAnalysis(8, false, 1, false)
                    .evaluate(g.contacts(0), g.centreOfMass(), g.characteristicLength());
        }

        @Override
        public Set<String> bodies() {
            return physics.bodies().keySet();
        }

        private PhysicsBody body(String name) {
            return physics.body(name)
                    .orElseThrow(() -> new IllegalArgumentException("no body " + name));
        }

        @Override
        public Pose pose(String name) {
            return body(name).pose();
        }

        @Override
        public Pose prototypePose(String name) {
            return body(name).prototypePose();
        }

        @Override
        public Vec3 velocity(String name) {
            return body(name).linearVelocity();
        }

        @Override
        public Set<String> touching(String name) {
            return physics.touching(name, TOUCH_DISTANCE);
        }

        @Override
        public Vec3 up() {
            return gravity.length() == 0 ? Vec3.Y : gravity.times(-1).normalized();
        }
    }
}
