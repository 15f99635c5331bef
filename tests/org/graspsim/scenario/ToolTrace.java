package org.graspsim.scenario;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;
import org.graspsim.kinematics.CartesianPath;
import org.graspsim.robot.Robot;

/**
 * A rig that records the pose of the body "tool" after every step (world frame, cm), for the arm
 * motion tests of both arm models ({@link ArmMotionsTest}, {@link DynamicArmMotionTest}).
 */
final class ToolTrace implements Rig {
    private final Rig rig;

    /** The tool's position after each step, cm. */
    final List<Vec3> positions = new ArrayList<>();

    /** The tool's rotation after each step. */
    final List<Quat> rotations = new ArrayList<>();

    ToolTrace(Rig rig) {
        this.rig = rig;
    }

    /**
     * The largest distance of recorded positions from the straight line through two points.
     *
     * @param positions a slice of {@link #positions}
     * @param a the line's start, cm
     * @param b the line's end, cm
     * @return cm
     */
    static double worstOffLine(List<Vec3> positions, Vec3 a, Vec3 b) {
        CartesianPath line = new CartesianPath(Pose.of(a), Pose.of(b));
        return positions.stream().mapToDouble(line::distanceFromLine).max().orElseThrow();
    }

    @Override
    public String description() {
        return rig.description();
    }

    @Override
    public List<Robot> robots() {
        return rig.robots();
    }

    @Override
    public double timestep() {
        return rig.timestep();
    }

    @Override
    public void step() {
        rig.step();
        Pose p = rig.bodies().orElseThrow().prototypePose("tool");
        positions.add(p.position());
        rotations.add(p.rotation());
    }

    @Override
    public Optional<BodyProbe> bodies() {
        return rig.bodies();
    }

    @Override
    public Set<String> robotBodies() {
        return rig.robotBodies();
    }

    @Override
    public void close() {
        rig.close();
    }
}
