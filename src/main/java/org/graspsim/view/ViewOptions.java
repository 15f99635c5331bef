package org.graspsim.view;

/**
 * What the viewer shows; each is toggled by a key in the window.
 *
 * @param split two independent views side by side (thesis fig. 6.5)
 * @param wireframe polygon outlines only, to see through objects (thesis fig. 6.6, 4.1.8)
 * @param contacts contact points as small red spheres (thesis 6.7)
 * @param forces an arrow at each contact point along its normal, its length growing with the
 *     contact force
 * @param rendering whether to draw at all: off saves the drawing time while the simulation
 *     runs on (thesis 4.1.8)
 */
public record ViewOptions(
        boolean split, boolean wireframe, boolean contacts, boolean forces, boolean rendering) {
    /** One solid view, no contacts, rendering on. */
    public static final ViewOptions DEFAULT = new ViewOptions(false, false, false, false, true);

    /**
     * Toggles split screen.
     *
     * @return the options with split flipped
     */
    public ViewOptions toggleSplit() {
        return new ViewOptions(!split, wireframe, contacts, forces, rendering);
    }

    /**
     * Toggles wireframe.
     *
     * @return the options with wireframe flipped
     */
    public ViewOptions toggleWireframe() {
        return new ViewOptions(split, !wireframe, contacts, forces, rendering);
    }

    /**
     * Toggles contact points.
     *
     * @return the options with contacts flipped
     */
    public ViewOptions toggleContacts() {
        return new ViewOptions(split, wireframe, !contacts, forces, rendering);
    }

    /**
     * Toggles force arrows (they are drawn only while contacts are shown).
     *
     * @return the options with forces flipped
     */
    public ViewOptions toggleForces() {
        return new ViewOptions(split, wireframe, contacts, !forces, rendering);
    }

    /**
     * Toggles rendering.
     *
     * @return the options with rendering flipped
     */
    public ViewOptions toggleRendering() {
        return new ViewOptions(split, wireframe, contacts, forces, !rendering);
    }
}
