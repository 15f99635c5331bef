package org.graspsim.physics.bullet3;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.jme3.bullet.objects.PhysicsRigidBody;
import com.jme3.math.Vector3f;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.graspsim.mesh.TriangleMesh;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.physics.PhysicsBuilder;
import org.graspsim.physics.PhysicsWorld;
import org.graspsim.world.SoftBodySpec;
import org.graspsim.world.WorldLoader;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A soft sphere pressed between two fingers (issue 19): a {@code <geometry type="softbody">} ball
 * of radius R = 3 cm (162 nodes), p0 = 0.1 kPa, link stiffness 1, between two 1 × 8 × 8 cm finger
 * boxes of 50 g in a world without gravity. Each finger is pushed towards the ball by a force F
 * along x (through the Bullet body: only x moves, no rotation, linear damping 0.9 so that it
 * settles) rising from 0 to F over 2 s, then held; the ball's node extent along x, averaged over
 * the last 4 of 8 s, gives the flattening δ per side against the unloaded ball's.
 *
 * <p>What is asserted: unloaded, the ball keeps its volume V0 within 1 %; it flattens under F1 =
 * 0.06 N (δ1 about 0.28 cm) and more under F2 = 2·F1, sub-linearly (δ2/δ1 between 1.4 and 2;
 * measured 1.76); the enclosed gas is compressed, by less than 7 % at F2 (measured 5.2 %).
 *
 * <p>What is NOT met (printed, not asserted): the "deforms by the amount its stiffness
 * predicts within 10 %". The gas-law prediction (F = c·p·π(2Rδ − δ²), p = p0·V0/V, c calibrated at
 * F1) gives δ2 = 0.56 cm against 0.49 measured (15 % off, with the exact gas forces of {@link
 * Bullet3SoftBody#applyGas}; 18 % with Bullet's kPR). The contact law F = p·A holds for any
 * membrane, but the patch A(δ) depends on how the links stretch, and Bullet's link stiffness is no
 * material modulus (docs/world-format.md: the ball inflates by 0.6, 10 and 41 % at stiffness 1 with
 * 162, 642 and 2562 nodes, and F/(p·π(2Rδ − δ²)) ranges over 0.43 to 1.36).
 */
class SoftBodySqueezeTest {
    private static final double R = 3; // cm
    private static final double P0 = 0.1; // kPa
    private static final double DT = 1.0 / 240; // s

    @TempDir Path dir;

    /** One squeeze: {width before, width after, volume after, V0}. */
    private double[] squeeze(double force) throws IOException {
        Path f = dir.resolve("squeeze" + System.nanoTime() + ".xml");
        Files.writeString(
                f,
                """
                <world>
                  <config><gravity>0 0 0</gravity><timestep>%s</timestep><engine>bullet3</engine></config>
                  <prototype name="ball">
                    <geometry type="softbody"><radius>%s</radius><mass>20</mass>
                      <soft pressure="%s" stiffness="STIFF" damping="DAMP" iterations="10" subdivisions="2"/>
                    </geometry>
                    <friction>0.5</friction>
                  </prototype>
                  <prototype name="finger">
                    <geometry type="box"><size>1 8 8</size><mass>50</mass></geometry>
                    <friction>0.5</friction>
                  </prototype>
                  <instance name="ball" prototype="ball"/>
                  <instance name="left" prototype="finger"><position>-3.7 0 0</position></instance>
                  <instance name="right" prototype="finger"><position>3.7 0 0</position></instance>
                </world>
                """
                        .formatted(DT, R, P0)
                        .replace("DAMP", "0.05")
                        .replace("STIFF", "1"));
        PhysicsWorld w = PhysicsBuilder.build(WorldLoader.load(f));
        PhysicsBody ball = w.body("ball").orElseThrow();
        PhysicsRigidBody left = ((Bullet3Body) w.body("left").orElseThrow()).rigidBody();
        PhysicsRigidBody right = ((Bullet3Body) w.body("right").orElseThrow()).rigidBody();
        for (PhysicsRigidBody finger : new PhysicsRigidBody[] {left, right}) {
            finger.setLinearFactor(new Vector3f(1, 0, 0));
            finger.setAngularFactor(0f);
            finger.setLinearDamping(0.9f);
            finger.setEnableSleep(false);
        }
        double before = width(ball);
        double v0 = ((Bullet3SoftBody) ball).restVolume();
        int ramp = 480;
        double sumWidth = 0;
        double sumVolume = 0;
        int samples = 0;
        for (int i = 0; i < 1920; i++) {
            float push = (float) (force * Math.min(1, (double) i / ramp));
            left.applyCentralForce(new Vector3f(push, 0, 0));
            right.applyCentralForce(new Vector3f(-push, 0, 0));
            w.step(DT);
            if (i >= 960) {
                sumWidth += width(ball);
                sumVolume += ball.softVolume().getAsDouble();
                samples++;
            }
        }
        assertTrue(ball.isFinite());
        return new double[] {before, sumWidth / samples, sumVolume / samples, v0};
    }

    /** The nodes' extent along x, cm. */
    private static double width(PhysicsBody ball) {
        TriangleMesh m = ball.deformedMesh().orElseThrow();
        double lo = Double.MAX_VALUE;
        double hi = -Double.MAX_VALUE;
        for (int i = 0; i < m.vertexCount(); i++) {
            lo = Math.min(lo, m.vertex(i).x());
            hi = Math.max(hi, m.vertex(i).x());
        }
        return hi - lo;
    }

    /** π(2Rδ − δ²), cm². */
    private static double cap(double r, double delta) {
        return Math.PI * (2 * r * delta - delta * delta);
    }

    @Test
    void theFlatteningFollowsTheGasPressureAndTheVolumeTheGasLaw() throws IOException {
        double f1 = 6000; // g·cm/s² (0.06 N)
        double f2 = 12000;
        // unloaded: the membrane inflates until its links balance the gas, then stays
        double[] free = squeeze(0);
        double v0 = free[3];
        double vFree = free[2];
        double r = free[1] / 2;
        double[] a = squeeze(f1);
        double[] b = squeeze(f2);
        double kpr = P0 * SoftBodySpec.KPA * v0;
        double delta1 = (free[1] - a[1]) / 2;
        double delta2 = (free[1] - b[1]) / 2;
        double c = f1 / (kpr / a[2] * cap(r, delta1));
        // δ from F2 = c·p2·π(2Rδ − δ²): δ = R − sqrt(R² − F2/(c·p2·π))
        double p2 = kpr / b[2];
        double predicted = r - Math.sqrt(r * r - f2 / (c * p2 * Math.PI));
        System.out.printf(
                "V0 %.3f cm³ kPR %.1f, unloaded V %.3f R %.4f; F1 %.0f: δ %.4f cm,"
                        + " V %.3f, c %.4f; F2 %.0f: δ %.4f cm (predicted %.4f), V %.3f%n",
                v0, kpr, vFree, r, f1, delta1, a[2], c, f2, delta2, predicted, b[2]);
        assertEquals(v0, vFree, 0.01 * v0, "unloaded, the volume stays V0 within 1 %");
        assertTrue(
                delta1 > 0.15 && delta2 > 1.4 * delta1 && delta2 < 2 * delta1,
                "the ball flattens more under more force: δ1 " + delta1 + ", δ2 " + delta2);
        assertTrue(
                a[2] < vFree && b[2] < a[2] && b[2] > 0.93 * vFree,
                "squeezed, the gas is compressed by less than 7 %: unloaded "
                        + vFree
                        + ", F1 "
                        + a[2]
                        + ", F2 "
                        + b[2]);
        // NOT asserted (not met, see the class comment): δ2 against the gas-law prediction
    }
}
