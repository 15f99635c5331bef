package org.graspsim.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.bullet3.Bullet3Awake;
import org.graspsim.physics.jbullet.JBulletAwake;
import org.graspsim.record.WorldState;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.world.PhysicsEngine;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * Contact friction against closed forms on both engines (issue 19).
 *
 * <p>Static and kinetic: a 10 × 4 × 10 cm block of 100 g with {@code <friction static="0.6"
 * kinetic="0.4"/>} on a plane tilted by θ about z whose own coefficients are 1, so the pair's are
 * μs = 0.6 (atan μs = 30.96°) and μk = 0.4 (atan μk = 21.80°). Below atan μs the block stays put;
 * above it slides down with a = g (sin θ − μk cos θ).
 *
 * <p>Torsional, a flat square plate and a disc (a flat cylinder, with its rim contacts {@link
 * DiscRim}; see docs/world-format.md): an a × 1 × a plate (a = 8 cm, m = 100 g) spinning at ω0
 * about the vertical on a level plane. The plate's own friction is 0 and the plane's 1, so the
 * contact has no Coulomb friction (μ = 0·1) and its torsional length is γ = γplate·μplane +
 * γplane·μplate = γplate. The torsional torque γ·N = γ·m·g brakes the spin, I·dω/dt = −γ·m·g with I
 * = m·a²/6, so ω falls linearly and the plate stops after t = ω0·I/(γ·m·g) = ω0·a²/(6·γ·g),
 * whatever its mass and however N is spread over the contact points. The same for a sphere of
 * radius r spinning about the vertical on its one contact point (friction 1 on both, as the point
 * does not slide): I = 2/5·m·r², t = 0.4·ω0·r²/(γ·g).
 */
class ContactFrictionTest {
    private static final double G = 981; // cm/s²
    private static final String TWO = "<friction static=\"0.6\" kinetic=\"0.4\"/>";

    @TempDir Path dir;

    private SimulatedWorld load(String xml, PhysicsEngine engine) throws IOException {
        Path f = dir.resolve("w" + System.nanoTime() + ".xml");
        Files.writeString(f, xml);
        SimulatedWorld w = SimulatedWorld.load(f, engine);
        for (PhysicsBody b : w.physics().bodies().values()) {
            JBulletAwake.keep(b);
            Bullet3Awake.keep(b);
        }
        return w;
    }

    private SimulatedWorld incline(double degrees, String friction, PhysicsEngine engine)
            throws IOException {
        double t = Math.toRadians(degrees);
        // the block's centre 3 cm above the plane's centre along the plane's normal: touching
        double x = -3 * Math.sin(t);
        double y = 3 * Math.cos(t);
        return load(
                """
                <world>
                  <config><gravity>0 -981 0</gravity><timestep>0.002</timestep></config>
                  <prototype name="plane" static="true">
                    <geometry type="box"><size>400 2 20</size></geometry>
                    <friction static="1" kinetic="1"/>
                  </prototype>
                  <prototype name="block">
                    <geometry type="box"><size>10 4 10</size><mass>100</mass></geometry>
                    %s
                  </prototype>
                  <instance name="plane" prototype="plane"><rotationaxis>0 0 1 %s</rotationaxis></instance>
                  <instance name="block" prototype="block"><position>%s %s 0</position><rotationaxis>0 0 1 %s</rotationaxis></instance>
                </world>
                """
                        .formatted(friction, degrees, x, y, degrees),
                engine);
    }

    private static PhysicsBody body(SimulatedWorld w, String name) {
        return w.physics().body(name).orElseThrow();
    }

    /** Down the slope, unit. */
    private static Vec3 downhill(double degrees) {
        double t = Math.toRadians(degrees);
        return new Vec3(-Math.cos(t), -Math.sin(t), 0);
    }

    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void belowTheStaticAngleTheBlockStaysPutForTenSeconds(PhysicsEngine engine) throws IOException {
        // 25°: above atan μk, so kinetic friction alone would let it slide at 59 cm/s²
        SimulatedWorld w = incline(25, TWO, engine);
        w.simulator().step(0.1); // the contact settles (placed touching, it sinks in slightly)
        Vec3 start = body(w, "block").pose().position();
        double worst = 0;
        for (int i = 0; i < 100; i++) {
            w.simulator().step(0.1);
            worst = Math.max(worst, body(w, "block").pose().position().distance(start));
        }
        assertTrue(worst < 0.05, engine + ": the block moved up to " + worst + " cm in 10 s");
        // the control: with the kinetic coefficient alone it slides away
        SimulatedWorld k = incline(25, "<friction>0.4</friction>", engine);
        Vec3 from = body(k, "block").pose().position();
        k.simulator().step(1.0);
        assertTrue(
                body(k, "block").pose().position().distance(from) > 10,
                engine + ": μ = 0.4 alone slides");
    }

    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void aboveTheStaticAngleItSlidesWithTheKineticAcceleration(PhysicsEngine engine)
            throws IOException {
        double degrees = 35;
        double t = Math.toRadians(degrees);
        double expected = G * (Math.sin(t) - 0.4 * Math.cos(t)); // 241.2 cm/s²
        double measured = acceleration(incline(degrees, TWO, engine), degrees);
        assertEquals(
                expected,
                measured,
                0.02 * expected,
                engine + ": g (sin θ − μk cos θ) = " + expected + " cm/s², measured " + measured);
    }

    /** The mean acceleration down the slope from 0.3 s to 1.3 s, cm/s². */
    private static double acceleration(SimulatedWorld w, double degrees) {
        w.simulator().step(0.3);
        double v1 = body(w, "block").linearVelocity().dot(downhill(degrees));
        w.simulator().step(1.0);
        double v2 = body(w, "block").linearVelocity().dot(downhill(degrees));
        return (v2 - v1) / 1.0;
    }

    // ---- torsional friction ------------------------------------------------------------------

    private static final double A = 8; // cm, the plate's side
    private static final double SPHERE = 1.5; // cm, the sphere's radius
    private static final double OMEGA0 = 10; // rad/s

    private SimulatedWorld spinner(
            String geometry, double height, String friction, PhysicsEngine engine)
            throws IOException {
        return load(
                """
                <world>
                  <config><gravity>0 -981 0</gravity><timestep>0.002</timestep></config>
                  <prototype name="plane" static="true">
                    <geometry type="box"><size>100 2 100</size></geometry>
                    <friction>1</friction>
                  </prototype>
                  <prototype name="disc">
                    %s
                    %s
                  </prototype>
                  <instance name="plane" prototype="plane"/>
                  <instance name="disc" prototype="disc"><position>0 %s 0</position></instance>
                </world>
                """
                        .formatted(geometry, friction, height),
                engine);
    }

    private SimulatedWorld plate(String friction, PhysicsEngine engine) throws IOException {
        return spinner(
                "<geometry type=\"box\"><size>"
                        + A
                        + " 1 "
                        + A
                        + "</size><mass>100</mass></geometry>",
                1.5,
                friction,
                engine);
    }

    private static final double DISC_R = 4; // cm, the disc's radius
    private static final double DISC_H = 1; // cm, its thickness

    /** A flat cylinder (radius 4 cm, 1 cm thick, 100 g) lying on a cap: a {@link DiscRim} disc. */
    private SimulatedWorld disc(String friction, PhysicsEngine engine) throws IOException {
        return spinner(
                "<geometry type=\"cylinder\"><radius>"
                        + DISC_R
                        + "</radius><length>"
                        + DISC_H
                        + "</length><mass>100</mass></geometry>",
                1 + DISC_H / 2,
                friction,
                engine);
    }

    private SimulatedWorld sphere(String friction, PhysicsEngine engine) throws IOException {
        return spinner(
                "<geometry type=\"sphere\"><radius>"
                        + SPHERE
                        + "</radius><mass>100</mass></geometry>",
                1 + SPHERE,
                friction,
                engine);
    }

    /** Settles the body on the plane, then spins it up to ω0 about the vertical. */
    private static void spin(SimulatedWorld w) {
        w.simulator().step(0.1);
        PhysicsBody d = body(w, "disc");
        d.setVelocities(d.linearVelocity(), new Vec3(0, OMEGA0, 0));
    }

    /** The time from the spin-up until the spin is gone, s (at most 2·limit). */
    private static double stopTime(SimulatedWorld w, double limit) {
        spin(w);
        double dt = w.simulator().timestep();
        double t = 0;
        PhysicsBody d = body(w, "disc");
        // stopped: below the speed that one step of braking takes off (>= 0.009 rad/s here)
        while (Math.abs(d.angularVelocity().y()) > 0.005 && t < 2 * limit) {
            w.simulator().singleStep();
            t += dt;
        }
        return t;
    }

    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void aSpinningPlateStopsInTheTimeItsTorsionalFrictionPredicts(PhysicsEngine engine)
            throws IOException {
        double gamma = 0.05; // cm
        double predicted = OMEGA0 * A * A / (6 * gamma * G); // 2.175 s
        SimulatedWorld w = plate("<friction torsional=\"" + gamma + "\">0</friction>", engine);
        double t = stopTime(w, predicted);
        assertEquals(
                predicted,
                t,
                0.05 * predicted,
                engine
                        + ": ω0·a²/(6·γ·g) = "
                        + predicted
                        + " s, the plate stopped after "
                        + t
                        + " s");
        Vec3 p = body(w, "disc").pose().position();
        assertTrue(Math.hypot(p.x(), p.z()) < 0.5, engine + ": it spun in place: " + p);
    }

    /**
     * The disc: a cylinder of radius R = 4 cm, 1 cm thick, 100 g, lying flat, its own
     * friction 0 on a plane of 1 (so γ = γdisc and no Coulomb friction), spun at ω0 = 10 rad/s. The
     * torsional torque is γ·N = γ·m·g (docs/world-format.md: γ·N of each point, summed), I =
     * m·R²/2, so ω falls at γ·m·g/I = 2·γ·g/R² and the disc stops after t = ω0·R²/(2·γ·g) = 1.631
     * s, whatever its mass.
     */
    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void aSpinningDiscStopsInTheTimeItsTorsionalFrictionPredicts(PhysicsEngine engine)
            throws IOException {
        double gamma = 0.05; // cm
        double predicted = OMEGA0 * DISC_R * DISC_R / (2 * gamma * G); // 1.631 s
        SimulatedWorld w = disc("<friction torsional=\"" + gamma + "\">0</friction>", engine);
        double t = stopTime(w, predicted);
        assertEquals(
                predicted,
                t,
                0.05 * predicted,
                engine
                        + ": ω0·R²/(2·γ·g) = "
                        + predicted
                        + " s, the disc stopped after "
                        + t
                        + " s");
        PhysicsBody d = body(w, "disc");
        Vec3 p = d.pose().position();
        assertTrue(Math.hypot(p.x(), p.z()) < 0.5, engine + ": it spun in place: " + p);
        assertEquals(1 + DISC_H / 2, p.y(), 0.01, engine + ": it lies on the plane");
    }

    /**
     * Without any friction the disc spins on, flat: the rim contacts ({@link DiscRim}) keep it from
     * rocking (before them it wobbled at 1 to 5 rad/s about horizontal axes and lost 40 % of its
     * spin in 2.5 s on JBullet). Single steps still jolt it by up to about 0.5 rad/s, so the test
     * bounds the root mean square of that rate and the tilt of its axis.
     */
    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void withoutFrictionTheDiscSpinsOnFlat(PhysicsEngine engine) throws IOException {
        SimulatedWorld w = disc("<friction>0</friction>", engine);
        spin(w);
        PhysicsBody d = body(w, "disc");
        double squares = 0; // (rad/s)², rates about horizontal axes
        double tilt = 0; // rad, the largest angle between the disc's axis and the vertical
        int n = 0;
        double dt = w.simulator().timestep();
        for (double t = 0; t < 2.5; t += dt) {
            w.simulator().singleStep();
            Vec3 om = d.angularVelocity();
            squares += om.x() * om.x() + om.z() * om.z();
            n++;
            Vec3 axis = d.pose().rotation().rotate(new Vec3(0, 1, 0));
            tilt = Math.max(tilt, Math.acos(Math.min(1, axis.y())));
        }
        double rms = Math.sqrt(squares / n);
        assertEquals(OMEGA0, d.angularVelocity().y(), 0.01 * OMEGA0, engine + ": ω after 2.5 s");
        assertTrue(rms < 0.1, engine + ": it rocked at " + rms + " rad/s (root mean square)");
        assertTrue(tilt < 0.02, engine + ": its axis tilted by up to " + tilt + " rad");
        assertEquals(1 + DISC_H / 2, d.pose().position().y(), 0.01, engine + ": it lies flat");
    }

    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void aSpinningSphereStopsInTheTimeItsTorsionalFrictionPredicts(PhysicsEngine engine)
            throws IOException {
        double gamma = 0.01; // cm
        double predicted = 0.4 * OMEGA0 * SPHERE * SPHERE / (gamma * G); // 0.917 s
        double t =
                stopTime(
                        sphere("<friction torsional=\"" + gamma + "\">1</friction>", engine),
                        predicted);
        assertEquals(
                predicted,
                t,
                0.05 * predicted,
                engine
                        + ": 0.4·ω0·r²/(γ·g) = "
                        + predicted
                        + " s, the sphere stopped after "
                        + t
                        + " s");
    }

    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void withoutTorsionalFrictionTheFrictionlessPlateSpinsOn(PhysicsEngine engine)
            throws IOException {
        SimulatedWorld w = plate("<friction>0</friction>", engine);
        spin(w);
        w.simulator().step(2.5);
        double omega = body(w, "disc").angularVelocity().y();
        assertEquals(OMEGA0, omega, 0.01 * OMEGA0, engine + ": ω after 2.5 s");
    }

    /**
     * Rolling friction: a sphere of radius r rolling at v0 without slipping; the couple γ·N against
     * its rotation and the contact's friction force f give m·dv/dt = −f and I·dω/dt = f·r − γ·N
     * with v = ω·r, so it decelerates at a = γ·g·r/(r² + I/m) = 5·γ·g/(7·r).
     */
    @ParameterizedTest
    @EnumSource(PhysicsEngine.class)
    void aRollingSphereSlowsDownAsItsRollingFrictionPredicts(PhysicsEngine engine)
            throws IOException {
        double gamma = 0.05; // cm
        double expected = 5 * gamma * G / (7 * SPHERE); // 23.4 cm/s²
        SimulatedWorld w = sphere("<friction rolling=\"" + gamma + "\">1</friction>", engine);
        w.simulator().step(0.1);
        PhysicsBody b = body(w, "disc");
        double v0 = 20; // cm/s along x; rolling: ω about −z
        b.setVelocities(new Vec3(v0, 0, 0), new Vec3(0, 0, -v0 / SPHERE));
        w.simulator().step(0.1);
        double v1 = b.linearVelocity().x();
        w.simulator().step(0.5);
        double v2 = b.linearVelocity().x();
        double measured = (v1 - v2) / 0.5;
        assertEquals(
                expected,
                measured,
                0.05 * expected,
                engine + ": 5·γ·g/(7·r) = " + expected + " cm/s², measured " + measured);
        // JBullet brakes after its solver, so the slip of one step's braking remains:
        // γ·m·g·dt / I = 0.109 rad/s
        double oneStep = gamma * 100 * G * w.simulator().timestep() / (0.4 * 100 * SPHERE * SPHERE);
        assertEquals(
                v2 / SPHERE,
                -b.angularVelocity().z(),
                1.5 * oneStep,
                engine + ": it still rolls without slipping");
    }

    @Test
    void aSnapshotOfASpinningDiscContinuesBitIdenticallyOnJBullet() throws IOException {
        SimulatedWorld w =
                plate(
                        "<friction torsional=\"0.05\" rolling=\"0.01\">0.3</friction>",
                        PhysicsEngine.JBULLET);
        spin(w);
        w.simulator().step(0.3);
        WorldState s = WorldState.capture(w, "w");
        w.simulator().step(0.5);
        Vec3 first = body(w, "disc").angularVelocity();
        s.restore(w, dir.resolve("snapshot"));
        w.simulator().step(0.5);
        assertEquals(first, body(w, "disc").angularVelocity(), "ω, bit for bit");
    }

    /**
     * A disc's rim contacts are child manifolds of a compound shape; a JBullet snapshot restores
     * them (by body pair and manifold ordinal) and the spinning disc continues bit for bit.
     */
    @Test
    void aSnapshotOfASpinningRealDiscContinuesBitIdenticallyOnJBullet() throws IOException {
        SimulatedWorld w =
                disc(
                        "<friction torsional=\"0.05\" rolling=\"0.01\">0.3</friction>",
                        PhysicsEngine.JBULLET);
        spin(w);
        w.simulator().step(0.3);
        WorldState s = WorldState.capture(w, "w");
        w.simulator().step(0.5);
        Vec3 first = body(w, "disc").angularVelocity();
        Vec3 where = body(w, "disc").pose().position();
        s.restore(w, dir.resolve("disc-snapshot"));
        w.simulator().step(0.5);
        assertEquals(first, body(w, "disc").angularVelocity(), "ω, bit for bit");
        assertEquals(where, body(w, "disc").pose().position(), "position, bit for bit");
    }
}
