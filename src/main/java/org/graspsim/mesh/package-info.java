/**
 * Polygon meshes from files (thesis 4.1.4, 6.1.3): Wavefront OBJ, Open Inventor ASCII and OFF
 * readers ({@link org.graspsim.mesh.MeshFiles}), the immutable {@link
 * org.graspsim.mesh.TriangleMesh}, mass properties (thesis 6.2), a convexity test and convex hulls
 * for collision shapes. Pure Java: nothing here knows about the physics engine. Lengths are in the
 * file's units (cm once a world file's scale is applied).
 */
package org.graspsim.mesh;
