package org.graspsim.core;

/** Argument checks that name the argument, the value and the bound, and return the argument. */
public final class Checks {
    private Checks() {}

    /**
     * Requires a finite value.
     *
     * @param value the value
     * @param name the argument's name
     * @return the value
     */
    public static double finite(double value, String name) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be finite, was " + value);
        }
        return value;
    }

    /**
     * Requires a value greater than zero.
     *
     * @param value the value
     * @param name the argument's name
     * @return the value
     */
    public static double positive(double value, String name) {
        if (!(value > 0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be > 0 and finite, was " + value);
        }
        return value;
    }

    /**
     * Requires a value of at least zero.
     *
     * @param value the value
     * @param name the argument's name
     * @return the value
     */
    public static double nonNegative(double value, String name) {
        if (!(value >= 0) || !Double.isFinite(value)) {
            throw new IllegalArgumentException(name + " must be >= 0 and finite, was " + value);
        }
        return value;
    }

    /**
     * Requires an int in a closed range.
     *
     * @param value the value
     * @param min the lowest valid value
     * @param max the highest valid value
     * @param name the argument's name
     * @return the value
     */
    public static int inRange(int value, int min, int max, String name) {
        if (value < min || value > max) {
            throw new IllegalArgumentException(
                    name + " must be in [" + min + ", " + max + "], was " + value);
        }
        return value;
    }
}
