package org.graspsim.world;

/** The kinds of connector and joint (thesis 6.1.4). */
public enum JointType {
    /** No relative motion. */
    FIXED,
    /** Rotation about one axis; limits in degrees. */
    HINGE,
    /** Translation along one axis; limits in cm. */
    SLIDER,
    /** Free rotation about a point. */
    BALL;

    /**
     * The name used in world files.
     *
     * @return "fixed", "hinge", "slider" or "ball"
     */
    public String xmlName() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }
}
