package org.graspsim.mesh;

import java.util.Arrays;

/** A fixed-capacity open-addressing hash map from non-negative long keys to int values. */
final class LongIntMap {
    private static final long EMPTY = -1;
    private final long[] keys;
    private final int[] values;
    private final int mask;

    /**
     * Creates a map for up to {@code expected} keys.
     *
     * @param expected the most keys that will be put
     */
    LongIntMap(int expected) {
        int cap = Integer.highestOneBit(Math.max(4, expected) * 2 - 1) << 1;
        keys = new long[cap];
        values = new int[cap];
        mask = cap - 1;
        Arrays.fill(keys, EMPTY);
    }

    private int slot(long key) {
        long h = key * 0x9E3779B97F4A7C15L;
        int i = (int) (h ^ (h >>> 32)) & mask;
        while (keys[i] != EMPTY && keys[i] != key) {
            i = (i + 1) & mask;
        }
        return i;
    }

    /**
     * Puts a key unless present.
     *
     * @param key a key >= 0
     * @param value the value to store if the key is new
     * @return the value already stored, or -1 if the key was new (and is now stored)
     */
    int putIfAbsent(long key, int value) {
        int i = slot(key);
        if (keys[i] == key) {
            return values[i];
        }
        keys[i] = key;
        values[i] = value;
        return -1;
    }

    /**
     * Looks a key up.
     *
     * @param key a key >= 0
     * @return its value or -1
     */
    int get(long key) {
        int i = slot(key);
        return keys[i] == key ? values[i] : -1;
    }
}
