package org.graspsim.robot;

/** The robot reports a fault (the hand's HEARTBEAT says FAULT, a joint's fault flag is set). */
public class RobotFaultException extends RobotException {
    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message which robot and joints
     * @param cause the underlying exception, or null
     */
    public RobotFaultException(String message, Throwable cause) {
        super(message, cause);
    }
}
