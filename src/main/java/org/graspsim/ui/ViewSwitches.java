package org.graspsim.ui;

/**
 * The 3D viewer's display switches, as the panel sees them (thesis 6.7: split screen, wireframe,
 * contact points; plus force arrows and rendering on/off, thesis 4.1.8). Implemented by whoever
 * owns the viewer; safe to call from the Swing thread.
 */
public interface ViewSwitches {
    /** The switches. */
    enum Switch {
        /** Two independent views. */
        SPLIT,
        /** Edges only. */
        WIREFRAME,
        /** Contact points as red spheres. */
        CONTACTS,
        /** Contact force arrows. */
        FORCES,
        /** Rendering at all (off: the simulation runs on, undrawn). */
        RENDERING,
        /** Friction cones at the contact points. */
        CONES
    }

    /**
     * Whether a switch is on.
     *
     * @param s the switch
     * @return true when on
     */
    boolean isOn(Switch s);

    /**
     * Turns a switch on or off; the viewer shows it from its next frame.
     *
     * @param s the switch
     * @param on the new state
     */
    void set(Switch s, boolean on);
}
