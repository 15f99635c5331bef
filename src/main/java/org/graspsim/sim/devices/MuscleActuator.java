package org.graspsim.sim.devices;

import org.graspsim.control.muscle.AntagonisticPair;
import org.graspsim.control.muscle.McKibbenMuscle;
import org.graspsim.control.muscle.MuscleChamber;
import org.graspsim.control.muscle.ValveFlow;
import org.graspsim.core.Checks;
import org.graspsim.physics.PhysicsJoint;
import org.graspsim.world.DeviceType;

/**
 * A joint moved by an antagonistic pair of McKibben muscles, as the Shadow Hand C5M's joints are
 * (thesis 3.1; {@code reference/muscles.md}), with the C5M's controller structure: the joint's
 * controller turns the angle error into a pressure difference ΔP (this actuator's command, in bar);
 * the set points are P_f* = P0 + ΔP_hold + ΔP for the flexor and P_e* = P0 − ΔP_hold − ΔP for the
 * extensor (gauge, within 0 and the supply), and each muscle's own pressure controller opens its
 * fill valve (to the supply) or its empty valve (to the atmosphere) in proportion to its pressure
 * error ({@code valvegain} of full opening per bar), as the C5M's valve boards run two controllers
 * per muscle. ΔP_hold is the difference that holds the joint's start angle in the static pair
 * model, so that a world starts balanced.
 *
 * <p>Each step the chambers' pressures are integrated ({@link MuscleChamber}, with the muscles'
 * volume changing as they contract) in sub-steps of at most {@link #SUB_STEP} s, and the pair's
 * torque (plus a viscous {@code damping}) is applied to the joint. Coulomb joint friction ({@code
 * friction}, the tendons' and joint's) is realised as the engine's velocity motor with target 0 and
 * that torque as its limit, which holds the joint still until the muscles overcome it: the stiction
 * the thesis blames for the real hand's slow small moves (7.2).
 *
 * <p>Units at this boundary: angles from the joint in rad, torques in N·m (converted to the
 * engine's internal unit once), pressures in Pa inside, bar in the command and mbar in {@link
 * #flexorPressureMbar()}.
 */
public final class MuscleActuator implements Actuator {
    /** The longest pressure-integration sub-step (s). */
    public static final double SUB_STEP = 2.5e-4;

    /** Atmospheric pressure (Pa). */
    public static final double ATMOSPHERE = 101_325;

    private static final double BAR = 1e5;

    private final String name;
    private final PhysicsJoint joint;
    private final MuscleSettings settings;
    private final MuscleChamber flexor;
    private final MuscleChamber extensor;

    /** ΔP that holds the start angle (Pa) */
    private final double holdDifference;

    /** ΔP command from the controller (bar) */
    private double command;

    /**
     * The parameters of a muscle pair, its valves and controllers (SI units).
     *
     * @param pair the two muscles on the pulley
     * @param neutral the joint angle at which both muscles have the pretension (rad)
     * @param valve the fill and the empty valve (the same orifice)
     * @param supply the supply pressure (Pa, gauge)
     * @param common P0, the common pressure both set points start from (Pa, gauge)
     * @param valveGain valve opening per pressure error (1/Pa; 1 is fully open)
     * @param deadVolume tubing and valve volume per muscle (m³)
     * @param polytropic the chambers' exponent n (1 .. 1.4)
     * @param temperature the supply air's temperature (K)
     * @param damping viscous joint damping (N·m·s/rad)
     * @param friction Coulomb joint friction (N·m)
     */
    public record MuscleSettings(
            AntagonisticPair pair,
            double neutral,
            ValveFlow valve,
            double supply,
            double common,
            double valveGain,
            double deadVolume,
            double polytropic,
            double temperature,
            double damping,
            double friction) {
        /**
         * The parameters under the world file's element names, in its units (issue 19: what {@code
         * check} lists and {@code --report} writes), defaults included, in the order of
         * docs/world-format.md.
         *
         * @return name, value and unit of each
         */
        public java.util.List<FileValue> fileValues() {
            McKibbenMuscle m = pair.muscle();
            return java.util.List.of(
                    new FileValue("radius", m.initialRadius() * 1000, "mm"),
                    new FileValue("length", m.initialLength() * 1000, "mm"),
                    new FileValue("braidangle", Math.toDegrees(m.braidAngle()), "deg"),
                    new FileValue("endcorrection", m.endCorrection(), ""),
                    new FileValue("pulley", pair.pulleyRadius() * 1000, "mm"),
                    new FileValue("pretension", pair.pretension(), ""),
                    new FileValue("neutral", Math.toDegrees(neutral), "deg"),
                    new FileValue("supply", supply / BAR, "bar"),
                    new FileValue("common", common / BAR, "bar"),
                    new FileValue("orifice", valve.orificeDiameter() * 1000, "mm"),
                    new FileValue("discharge", valve.dischargeCoefficient(), ""),
                    new FileValue("criticalratio", valve.criticalRatio(), ""),
                    new FileValue("deadvolume", deadVolume * 1e6, "cm³"),
                    new FileValue("polytropic", polytropic, ""),
                    new FileValue("valvegain", valveGain * BAR, "per bar"),
                    new FileValue("damping", damping, "N·m·s/rad"),
                    new FileValue("friction", friction, "N·m"));
        }

        /** Validates the values that the records of the parts do not. */
        public MuscleSettings {
            Checks.positive(supply, "supply pressure (Pa)");
            Checks.nonNegative(common, "common pressure (Pa)");
            if (common > supply) {
                throw new IllegalArgumentException(
                        "common pressure "
                                + common / BAR
                                + " bar exceeds the supply "
                                + supply / BAR
                                + " bar");
            }
            Checks.positive(valveGain, "valve gain (1/Pa)");
            Checks.positive(temperature, "temperature (K)");
            Checks.nonNegative(damping, "damping (N·m·s/rad)");
            Checks.nonNegative(friction, "friction (N·m)");
            Checks.finite(neutral, "neutral angle (rad)");
        }
    }

    /**
     * One muscle parameter as the world file gives it.
     *
     * @param name the element's name
     * @param value in the file's unit
     * @param unit that unit ("" for a pure number)
     */
    public record FileValue(String name, double value, String unit) {}

    MuscleActuator(String name, PhysicsJoint joint, MuscleSettings settings) {
        this.name = name;
        this.joint = joint;
        this.settings = settings;
        double angle = joint.angle();
        this.holdDifference = holdDifference(settings, angle - settings.neutral());
        double pf = clampGauge(settings.common() + holdDifference);
        double pe = clampGauge(settings.common() - holdDifference);
        this.flexor =
                new MuscleChamber(settings.deadVolume(), settings.polytropic(), ATMOSPHERE + pf);
        this.extensor =
                new MuscleChamber(settings.deadVolume(), settings.polytropic(), ATMOSPHERE + pe);
    }

    /** ΔP (Pa) for which the pair's torque is zero at an angle from neutral, by bisection. */
    private static double holdDifference(MuscleSettings s, double angle) {
        double lo = -s.common();
        double hi = s.supply() - s.common();
        for (int i = 0; i < 100; i++) {
            double mid = (lo + hi) / 2;
            double pf = Math.max(0, Math.min(s.supply(), s.common() + mid));
            double pe = Math.max(0, Math.min(s.supply(), s.common() - mid));
            if (s.pair().torque(angle, pf, pe) < 0) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return (lo + hi) / 2;
    }

    private double clampGauge(double p) {
        return Math.max(0, Math.min(settings.supply(), p));
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public DeviceType type() {
        return DeviceType.MUSCLE;
    }

    @Override
    public PhysicsJoint joint() {
        return joint;
    }

    /**
     * The settings.
     *
     * @return the parameters
     */
    public MuscleSettings settings() {
        return settings;
    }

    @Override
    public void setCommand(double bar) {
        command = Checks.finite(bar, "pressure difference command (bar)");
    }

    @Override
    public double command() {
        return command;
    }

    /**
     * @return the flexor's gauge pressure (mbar)
     */
    public double flexorPressureMbar() {
        return (flexor.pressure() - ATMOSPHERE) / 100;
    }

    /**
     * @return the extensor's gauge pressure (mbar)
     */
    public double extensorPressureMbar() {
        return (extensor.pressure() - ATMOSPHERE) / 100;
    }

    @Override
    public void apply(double dt, int iterations) {
        double angle = joint.angle();
        double omega = joint.angularVelocity();
        double delta = holdDifference + command * BAR;
        double flexorTarget = clampGauge(settings.common() + delta);
        double extensorTarget = clampGauge(settings.common() - delta);
        int n = Math.max(1, (int) Math.ceil(dt / SUB_STEP - 1e-9));
        double h = dt / n;
        AntagonisticPair pair = settings.pair();
        double l0 = pair.muscle().initialLength();
        double rate = pair.pulleyRadius() * omega / l0; // dε_f/dt = −dε_e/dt
        double fromNeutral = angle - settings.neutral();
        for (int k = 0; k < n; k++) {
            chamber(flexor, flexorTarget, pair.flexorContraction(fromNeutral), rate, h);
            chamber(extensor, extensorTarget, pair.extensorContraction(fromNeutral), -rate, h);
        }
        double torque =
                pair.torque(
                                fromNeutral,
                                flexor.pressure() - ATMOSPHERE,
                                extensor.pressure() - ATMOSPHERE)
                        - settings.damping() * omega;
        joint.applyTorque(torque);
        if (settings.friction() > 0) {
            joint.driveVelocity(0, settings.friction(), dt);
        }
    }

    /** One sub-step of a chamber under its pressure controller. */
    private void chamber(
            MuscleChamber c,
            double targetGauge,
            double contraction,
            double contractionRate,
            double h) {
        double error = targetGauge - (c.pressure() - ATMOSPHERE);
        double opening = Math.max(-1, Math.min(1, settings.valveGain() * error));
        double supply = ATMOSPHERE + settings.supply();
        double mdot =
                opening > 0
                        ? opening
                                * settings.valve()
                                        .massFlow(supply, c.pressure(), settings.temperature())
                        : -opening
                                * settings.valve()
                                        .massFlow(ATMOSPHERE, c.pressure(), settings.temperature());
        double volume = settings.pair().muscle().volume(contraction);
        double volumeRate = settings.pair().muscle().volumeRate(contraction) * contractionRate;
        c.advance(c.pressureRate(mdot, volume, volumeRate, settings.temperature()), h, supply);
    }

    @Override
    public double[] state() {
        return new double[] {command, flexor.pressure(), extensor.pressure()};
    }

    @Override
    public void restore(double[] state) {
        command = state[0];
        flexor.setPressure(state[1]);
        extensor.setPressure(state[2]);
    }
}
