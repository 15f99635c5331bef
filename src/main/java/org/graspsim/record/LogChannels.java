package org.graspsim.record;

import java.util.List;

/**
 * What a simulation log records at every step: its bodies, sensors and controllers, by index.
 *
 * @param bodies body names, in index order
 * @param sensors sensors (controllers and couplings excluded), in index order
 * @param controllers controller names, in index order
 */
public record LogChannels(List<String> bodies, List<Sensor> sensors, List<String> controllers) {
    /** Copies the lists. */
    public LogChannels {
        bodies = List.copyOf(bodies);
        sensors = List.copyOf(sensors);
        controllers = List.copyOf(controllers);
    }

    /**
     * A recorded sensor.
     *
     * @param name full name
     * @param type the world-file type (jointangle, tactile, sum, ...)
     * @param size values per step (1, or the taxel count of a tactile array)
     */
    public record Sensor(String name, String type, int size) {}
}
