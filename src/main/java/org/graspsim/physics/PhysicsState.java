package org.graspsim.physics;

import java.util.List;

/**
 * The complete state of a physics world between two steps, in JBullet's own float values, so
 * that restoring it gives back exactly the numbers the engine had (thesis 4.1.7). Arrays are
 * stored as given (records compare them by reference: compare states field by field).
 *
 * @param bodies every body, in the world's creation order
 * @param joints every joint, in the world's creation order
 * @param manifolds the contact manifolds with their cached points, in the world's canonical
 *     manifold order
 */
public record PhysicsState(List<Body> bodies, List<Joint> joints, List<Manifold> manifolds) {
    /** Copies the lists. */
    public PhysicsState {
        bodies = List.copyOf(bodies);
        joints = List.copyOf(joints);
        manifolds = List.copyOf(manifolds);
    }

    /** Floats per transform: the basis row by row (9), then the origin (3), cm. */
    public static final int TRANSFORM_FLOATS = 12;

    /**
     * One rigid body.
     *
     * @param name full name
     * @param transform the world transform of the body frame ({@link #TRANSFORM_FLOATS})
     * @param interpolationTransform JBullet's interpolation transform (same layout)
     * @param velocity linear (cm/s) then angular (rad/s) velocity, world frame (6)
     * @param interpolationVelocity JBullet's interpolation velocities (6)
     * @param pendingTorques torques applied for the next step, in the order applied, 3 floats
     *     each, g·cm²/s²
     * @param activation JBullet's activation state
     * @param deactivationTime s the body has been nearly at rest
     */
    public record Body(String name, float[] transform, float[] interpolationTransform,
            float[] velocity, float[] interpolationVelocity, List<float[]> pendingTorques,
            int activation, float deactivationTime) {
        /** Copies the list. */
        public Body {
            pendingTorques = List.copyOf(pendingTorques);
        }
    }

    /**
     * One joint's state outside the bodies.
     *
     * @param name full name
     * @param value the unwrapped hinge angle, rad (slider: position, cm)
     * @param lowerLimit the hinge limit given to the physics, rad (NaN: none)
     * @param upperLimit likewise
     * @param motorOn whether the hinge's angular motor is on
     * @param motorVelocity its target velocity as last commanded, rad/s
     * @param motorImpulse its impulse per solver iteration as last commanded, g·cm²/s
     * @param kinematicPosition the commanded position of a kinematic joint, rad or cm
     */
    public record Joint(String name, double value, double lowerLimit, double upperLimit,
            boolean motorOn, double motorVelocity, double motorImpulse,
            double kinematicPosition) {}

    /**
     * A contact manifold of two bodies (JBullet's persistent contact cache).
     *
     * @param bodyA the manifold's first body
     * @param bodyB its second body
     * @param ordinal which of the two bodies' manifolds it is (several for compound shapes),
     *     0-based, in canonical order
     * @param points its cached points, in cache order
     */
    public record Manifold(String bodyA, String bodyB, int ordinal, List<Point> points) {
        /** Copies the list. */
        public Manifold {
            points = List.copyOf(points);
        }
    }

    /** Floats per contact point (see {@link Point#floats}). */
    public static final int POINT_FLOATS = 27;
    /** Ints per contact point (see {@link Point#ints}). */
    public static final int POINT_INTS = 6;

    /**
     * One cached contact point.
     *
     * @param floats localPointA (3), localPointB (3), positionWorldOnB (3), positionWorldOnA
     *     (3), normalWorldOnB (3), distance, combinedFriction, combinedRestitution,
     *     appliedImpulse, appliedImpulseLateral1, appliedImpulseLateral2, lateralFrictionDir1
     *     (3), lateralFrictionDir2 (3)
     * @param ints partId0, partId1, index0, index1, lifeTime, lateralFrictionInitialized (0/1)
     */
    public record Point(float[] floats, int[] ints) {}
}
