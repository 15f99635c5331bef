package org.graspsim.physics.bullet3;

import java.util.List;
import org.graspsim.core.InputFileException;
import org.graspsim.core.SourceLocation;
import org.graspsim.physics.BodyLayout;
import org.graspsim.physics.PhysicsWorld;
import org.graspsim.world.AssembledWorld;

/** Makes a native Bullet 3 world (Libbulletjme) of the builder's layouts. */
public final class Bullet3Engine {
    private Bullet3Engine() {}

    /**
     * Builds the Bullet 3 world.
     *
     * @param world the assembled world
     * @param layouts every body's layout, in creation order
     * @return the world
     */
    public static PhysicsWorld build(AssembledWorld world, List<BodyLayout> layouts) {
        throw new InputFileException(SourceLocation.of(world.description().file()),
                "the bullet3 engine is not built into this version yet; use jbullet");
    }
}
