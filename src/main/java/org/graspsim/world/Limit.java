package org.graspsim.world;

/**
 * Joint limits: degrees for hinges, cm for sliders.
 *
 * @param lower lower limit
 * @param upper upper limit, >= lower
 */
public record Limit(double lower, double upper) {}
