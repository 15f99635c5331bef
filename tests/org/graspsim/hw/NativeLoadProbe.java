package org.graspsim.hw;

/** Run in a child JVM by NativeLibraryTest: prints where the library came from, or why not. */
public final class NativeLoadProbe {
    private NativeLoadProbe() {}

    /**
     * Entry point.
     *
     * @param args unused
     */
    public static void main(String[] args) {
        try {
            System.out.println("LOADED " + NativeLibrary.load());
        } catch (NativeLibraryException e) {
            System.out.println("FAILED " + e.getMessage());
        }
    }
}
