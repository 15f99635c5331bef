package org.graspsim.world;

import org.graspsim.core.Bounds;

/**
 * The deformable-body parameters of a {@code <geometry type="softbody">} (issue 19, thesis chapter
 * 9): a closed membrane of nodes and links (Bullet 3's soft body, native engine only), filled with
 * gas at a rest pressure. Its rest shape is the geometry's sphere, box or closed mesh.
 *
 * <p>The mapping to Bullet's soft-body parameters (done in the Bullet 3 engine):
 *
 * <ul>
 *   <li>{@code pressure} p0 in kPa is the gas pressure at the rest volume V0: an ideal gas at
 *       constant temperature, p = p0·V0/V, with p0 in g/(cm·s²) (1 kPa = 10⁴ g/(cm·s²)) and V0 in
 *       cm³ the membrane's volume as built. The engine applies it to node i as p·∂V/∂x_i (the exact
 *       gradient of the enclosed volume, whose forces sum to zero), not through Bullet's kPR
 *       (p·rest area along the node normal, which does not sum to zero once deformed). A flat
 *       finger on the membrane carries F = p·A (A the flat contact patch; the membrane meets the
 *       finger tangentially, so its tension adds nothing normal to it). How A grows with the
 *       flattening δ depends on how the links stretch, which Bullet's position-based links do not
 *       state (see {@code stiffness}): the truncated-sphere estimate A = π(2Rδ − δ²) is not a
 *       prediction within 10 % (docs/world-format.md gives the measurements).
 *   <li>{@code stiffness} is Bullet's link stiffness kLST, 0..1: per position iteration a link
 *       removes the fraction kLST of its stretch (Gauss-Seidel over the links). It is not a
 *       material modulus: a lone link between nodes of mass m pulled apart by f settles at a
 *       stretch e = 2f·dt²/m·r/(1 − r), r = (1 − kLST)^iterations, so its spring constant depends
 *       on the node mass, the step and the iterations, and in a mesh also on the resolution (at
 *       kLST 1 a 3 cm, 0.1 kPa ball inflates by 0.6 %, 10 % and 41 % with 162, 642 and 2562 nodes).
 *   <li>{@code damping} is Bullet's velocity damping kDP, 0..1: the fraction of every node's
 *       velocity taken away per step (Bullet sets v = (x − x_before)/dt·(1 − kDP): absolute, not
 *       relative to the body's mean, so it also slows the body's free motion).
 *   <li>{@code volume} is Bullet's volume conservation coefficient kVC, 0..1 (0: off).
 *   <li>{@code iterations} is Bullet's position iterations per step for the links.
 *   <li>{@code subdivisions}: a sphere is an icosahedron subdivided this often (20·4ⁿ triangles), a
 *       box's faces are n+1 by n+1 grids; meshes are used as they are.
 * </ul>
 *
 * @param pressure p0, kPa (0 .. {@link #PRESSURE})
 * @param stiffness kLST, 0..1
 * @param damping kDP, 0..1
 * @param volume kVC, 0..1
 * @param iterations position iterations, {@link #ITERATIONS}
 * @param subdivisions tessellation level of a sphere or box, {@link #SUBDIVISIONS}
 */
public record SoftBodySpec(
        double pressure,
        double stiffness,
        double damping,
        double volume,
        int iterations,
        int subdivisions) {
    /** Bounds of the rest gas pressure, kPa. */
    public static final Bounds.Range PRESSURE = new Bounds.Range(0, 1000, "kPa");

    /** Bounds of the link stiffness, damping and volume conservation (Bullet's 0..1). */
    public static final Bounds.Range UNIT = new Bounds.Range(0, 1, "");

    /** Bounds of the position iterations per step. */
    public static final Bounds.Range ITERATIONS = new Bounds.Range(1, 100, "");

    /** Bounds of the tessellation level. */
    public static final Bounds.Range SUBDIVISIONS = new Bounds.Range(0, 5, "");

    /** Default rest pressure, kPa. */
    public static final double DEFAULT_PRESSURE = 0.1;

    /** Default link stiffness. */
    public static final double DEFAULT_STIFFNESS = 1;

    /** Default damping. */
    public static final double DEFAULT_DAMPING = 0.05;

    /** Default position iterations. */
    public static final int DEFAULT_ITERATIONS = 10;

    /** Default tessellation level (a sphere of 320 triangles, 162 nodes). */
    public static final int DEFAULT_SUBDIVISIONS = 2;

    /** 1 kPa in graspsim's pressure unit, g/(cm·s²). */
    public static final double KPA = 1e4;

    /** Checks the bounds. */
    public SoftBodySpec {
        if (!PRESSURE.contains(pressure)
                || !UNIT.contains(stiffness)
                || !UNIT.contains(damping)
                || !UNIT.contains(volume)
                || !ITERATIONS.contains(iterations)
                || !SUBDIVISIONS.contains(subdivisions)) {
            throw new IllegalArgumentException(
                    "soft body parameters out of bounds: "
                            + pressure
                            + " kPa, stiffness "
                            + stiffness
                            + ", damping "
                            + damping
                            + ", volume "
                            + volume
                            + ", iterations "
                            + iterations
                            + ", subdivisions "
                            + subdivisions);
        }
    }

    /**
     * The defaults.
     *
     * @return 0.1 kPa, stiffness 1, damping 0.05, no volume conservation, 10 iterations, 2
     *     subdivisions
     */
    public static SoftBodySpec defaults() {
        return new SoftBodySpec(
                DEFAULT_PRESSURE,
                DEFAULT_STIFFNESS,
                DEFAULT_DAMPING,
                0,
                DEFAULT_ITERATIONS,
                DEFAULT_SUBDIVISIONS);
    }
}
