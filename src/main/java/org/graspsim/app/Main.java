package org.graspsim.app;

/** Entry point. */
public final class Main {
    private Main() {}

    /**
     * Runs the command line.
     *
     * @param args the arguments
     */
    public static void main(String[] args) {
        System.out.println("graspsim");
    }
}
