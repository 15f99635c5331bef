/**
 * The physics world: the only package that imports JBullet ({@code com.bulletphysics}) and
 * {@code javax.vecmath}. It builds a JBullet {@code DiscreteDynamicsWorld} from an assembled
 * world description and answers queries (poses, joint angles, contacts) in graspsim's own
 * immutable types.
 *
 * <p>Internal units are the world file's: centimetres, grams, seconds, radians. So forces are in
 * g·cm/s² (1 N = 1e5), torques in g·cm²/s² (1 N·m = 1e7), impulses in g·cm/s. At this scale
 * JBullet's default collision margin (0.04 units) is 0.4 mm and its contact breaking threshold
 * (0.02 units) 0.2 mm, appropriate for 2 cm finger links (see shared/reference/jbullet-notes.md).
 */
package org.graspsim.physics;
