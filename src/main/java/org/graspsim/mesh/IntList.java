package org.graspsim.mesh;

import java.util.Arrays;

/** A growable list of ints. */
final class IntList {
    private int[] data;
    private int size;

    IntList() {
        this(8);
    }

    IntList(int capacity) {
        data = new int[Math.max(1, capacity)];
    }

    void add(int v) {
        if (size == data.length) {
            data = Arrays.copyOf(data, size * 2);
        }
        data[size++] = v;
    }

    int get(int i) {
        return data[i];
    }

    void set(int i, int v) {
        data[i] = v;
    }

    int size() {
        return size;
    }

    void clear() {
        size = 0;
    }

    /** Removes element i by moving the last one into its place. */
    void swapRemove(int i) {
        data[i] = data[--size];
    }

    int[] toArray() {
        return Arrays.copyOf(data, size);
    }
}
