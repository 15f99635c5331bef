package org.graspsim.sim;

/** The phases of one internal step, in the order they run (thesis 4.3). */
public enum StepPhase {
    /** The physics library advances the bodies by one timestep. */
    PHYSICS,
    /** Sensors read the new state. */
    SENSORS,
    /** The user hook (a control program) runs; it may change setpoints or record. */
    USER_HOOK,
    /** Controllers and motors set the actuation for the next step. */
    CONTROL
}
