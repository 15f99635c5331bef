package org.graspsim.view;

import static org.lwjgl.opengl.GL11.GL_AMBIENT;
import static org.lwjgl.opengl.GL11.GL_AMBIENT_AND_DIFFUSE;
import static org.lwjgl.opengl.GL11.GL_COLOR_BUFFER_BIT;
import static org.lwjgl.opengl.GL11.GL_COLOR_MATERIAL;
import static org.lwjgl.opengl.GL11.GL_COMPILE;
import static org.lwjgl.opengl.GL11.GL_DEPTH_BUFFER_BIT;
import static org.lwjgl.opengl.GL11.GL_DEPTH_TEST;
import static org.lwjgl.opengl.GL11.GL_DIFFUSE;
import static org.lwjgl.opengl.GL11.GL_FILL;
import static org.lwjgl.opengl.GL11.GL_FRONT_AND_BACK;
import static org.lwjgl.opengl.GL11.GL_LESS;
import static org.lwjgl.opengl.GL11.GL_LIGHT0;
import static org.lwjgl.opengl.GL11.GL_LIGHT1;
import static org.lwjgl.opengl.GL11.GL_LIGHTING;
import static org.lwjgl.opengl.GL11.GL_LIGHT_MODEL_AMBIENT;
import static org.lwjgl.opengl.GL11.GL_LINE;
import static org.lwjgl.opengl.GL11.GL_LINES;
import static org.lwjgl.opengl.GL11.GL_MODELVIEW;
import static org.lwjgl.opengl.GL11.GL_NORMALIZE;
import static org.lwjgl.opengl.GL11.GL_POSITION;
import static org.lwjgl.opengl.GL11.GL_PROJECTION;
import static org.lwjgl.opengl.GL11.GL_SCISSOR_TEST;
import static org.lwjgl.opengl.GL11.GL_SMOOTH;
import static org.lwjgl.opengl.GL11.GL_SPECULAR;
import static org.lwjgl.opengl.GL11.GL_TRIANGLES;
import static org.lwjgl.opengl.GL11.glBegin;
import static org.lwjgl.opengl.GL11.glCallList;
import static org.lwjgl.opengl.GL11.glClear;
import static org.lwjgl.opengl.GL11.glClearColor;
import static org.lwjgl.opengl.GL11.glColor3d;
import static org.lwjgl.opengl.GL11.glColorMaterial;
import static org.lwjgl.opengl.GL11.glDeleteLists;
import static org.lwjgl.opengl.GL11.glDepthFunc;
import static org.lwjgl.opengl.GL11.glDisable;
import static org.lwjgl.opengl.GL11.glEnable;
import static org.lwjgl.opengl.GL11.glEnd;
import static org.lwjgl.opengl.GL11.glEndList;
import static org.lwjgl.opengl.GL11.glGenLists;
import static org.lwjgl.opengl.GL11.glLightModelfv;
import static org.lwjgl.opengl.GL11.glLightfv;
import static org.lwjgl.opengl.GL11.glLineWidth;
import static org.lwjgl.opengl.GL11.glLoadMatrixf;
import static org.lwjgl.opengl.GL11.glMaterialfv;
import static org.lwjgl.opengl.GL11.glMatrixMode;
import static org.lwjgl.opengl.GL11.glMultMatrixf;
import static org.lwjgl.opengl.GL11.glNewList;
import static org.lwjgl.opengl.GL11.glNormal3d;
import static org.lwjgl.opengl.GL11.glNormal3f;
import static org.lwjgl.opengl.GL11.glPolygonMode;
import static org.lwjgl.opengl.GL11.glPopMatrix;
import static org.lwjgl.opengl.GL11.glPushMatrix;
import static org.lwjgl.opengl.GL11.glScalef;
import static org.lwjgl.opengl.GL11.glScissor;
import static org.lwjgl.opengl.GL11.glShadeModel;
import static org.lwjgl.opengl.GL11.glTranslated;
import static org.lwjgl.opengl.GL11.glVertex3d;
import static org.lwjgl.opengl.GL11.glVertex3f;
import static org.lwjgl.opengl.GL11.glViewport;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.graspsim.core.math.Vec3;
import org.graspsim.mesh.TriangleMesh;
import org.graspsim.sim.ContactPoint;
import org.graspsim.sim.SceneBody;
import org.graspsim.sim.SceneSnapshot;
import org.graspsim.world.AssembledWorld;
import org.graspsim.world.BodyPlan;
import org.graspsim.world.GeometrySpec;
import org.graspsim.world.Prototype;
import org.graspsim.world.Shape;
import org.graspsim.world.SimulationConfig.Colour;

/**
 * Draws snapshots of one world with OpenGL's fixed-function pipeline (thesis 6.7): each body's
 * geometry blocks from display lists made once per shape, placed by the body's prototype pose and
 * the block's pose, in its prototype's colour, lit by two directional lights over a ground grid;
 * contact points as small red spheres drawn over everything (so contacts hidden under an object
 * still show), with optional force arrows. Needs a current OpenGL context on the calling thread,
 * from construction to {@link #close()}.
 *
 * <p>The lights add up to at most 1 (ambient 0.3, key 0.55, fill 0.15) and have no specular part,
 * so a lit surface's colour is its prototype colour times one brightness: hues survive.
 */
final class SceneRenderer implements AutoCloseable {
    /** Contact sphere radius, cm. */
    static final double CONTACT_RADIUS = 0.3;

    /** Force arrow length per newton of contact force, cm. */
    static final double ARROW_CM_PER_NEWTON = 20;

    /** The longest force arrow, cm. */
    static final double MAX_ARROW_CM = 15;

    private static final double NEWTON = 1e5; // g·cm/s²

    /** Half the width of the ground grid, cm, and its spacing. */
    private static final int GRID_HALF = 200;

    private static final int GRID_STEP = 10;

    /** The grid lies this far below y = 0 (cm), so that a floor at y = 0 covers it. */
    private static final double GRID_DROP = 0.05;

    /** The gap between split views, pixels. */
    static final int SPLIT_GAP = 2;

    private final Map<String, Prototype> prototypes = new HashMap<>();

    /** drawn length of a friction cone's edges, cm */
    private static final double CONE_CM = 1.5;

    private final Palette palette;
    private final Map<Shape, Integer> lists = new HashMap<>();
    private int contactList;
    private boolean closed;

    /**
     * Prepares to draw a world's bodies.
     *
     * @param world the assembled world (its body plans give each body's geometry)
     */
    SceneRenderer(AssembledWorld world) {
        for (BodyPlan b : world.bodies()) {
            prototypes.put(b.prototype().name(), b.prototype());
        }
        palette = new Palette(world.config());
    }

    /**
     * Draws a frame into the current framebuffer: one view over the whole of it, or, in split mode,
     * the first camera's view on the left half and the second's on the right.
     *
     * @param snapshot what to draw
     * @param cameras the views: at least one, two for split mode
     * @param width framebuffer width, pixels
     * @param height framebuffer height, pixels
     * @param options what to show
     */
    void render(
            SceneSnapshot snapshot,
            List<Camera> cameras,
            int width,
            int height,
            ViewOptions options) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, width, height);
        glClearColor(0.05f, 0.05f, 0.05f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (options.split() && cameras.size() > 1) {
            int left = (width - SPLIT_GAP) / 2;
            renderView(snapshot, cameras.get(0), 0, 0, left, height, options);
            renderView(snapshot, cameras.get(1), width - left, 0, left, height, options);
        } else {
            renderView(snapshot, cameras.get(0), 0, 0, width, height, options);
        }
        glDisable(GL_SCISSOR_TEST);
    }

    /**
     * The viewports of a frame, for mapping the mouse: {x, y, width, height} per view, x from the
     * left, in the same units as the size given.
     *
     * @param split whether the frame is split
     * @param width the frame's width
     * @param height the frame's height
     * @return one or two viewports
     */
    static int[][] viewports(boolean split, int width, int height) {
        if (!split) {
            return new int[][] {{0, 0, width, height}};
        }
        int left = (width - SPLIT_GAP) / 2;
        return new int[][] {{0, 0, left, height}, {width - left, 0, left, height}};
    }

    private void renderView(
            SceneSnapshot snapshot,
            Camera camera,
            int x,
            int y,
            int w,
            int h,
            ViewOptions options) {
        glViewport(x, y, w, h);
        glScissor(x, y, w, h);
        Colour bg = Palette.BACKGROUND;
        glClearColor((float) bg.r(), (float) bg.g(), (float) bg.b(), 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(camera.projectionMatrix(w, h));
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(camera.viewMatrix());
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        drawGrid();
        setUpLights();
        glPolygonMode(GL_FRONT_AND_BACK, options.wireframe() ? GL_LINE : GL_FILL);
        if (options.wireframe()) {
            glDisable(GL_LIGHTING);
        }
        for (SceneBody b : snapshot.bodies()) {
            drawBody(b);
        }
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDisable(GL_LIGHTING);
        if (options.contacts()) {
            drawContacts(snapshot.contacts(), options.forces());
            if (options.cones()) {
                drawCones(snapshot);
            }
        }
    }

    private void drawGrid() {
        glDisable(GL_LIGHTING);
        Colour c = Palette.GRID;
        glColor3d(c.r(), c.g(), c.b());
        glLineWidth(1);
        glBegin(GL_LINES);
        for (int i = -GRID_HALF; i <= GRID_HALF; i += GRID_STEP) {
            glVertex3d(i, -GRID_DROP, -GRID_HALF);
            glVertex3d(i, -GRID_DROP, GRID_HALF);
            glVertex3d(-GRID_HALF, -GRID_DROP, i);
            glVertex3d(GRID_HALF, -GRID_DROP, i);
        }
        glEnd();
    }

    /** Two directional lights fixed in the world (set after the view matrix). */
    private static void setUpLights() {
        glEnable(GL_LIGHTING);
        glEnable(GL_NORMALIZE);
        glShadeModel(GL_SMOOTH);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, new float[] {0.3f, 0.3f, 0.3f, 1});
        light(GL_LIGHT0, new float[] {0.35f, 1f, 0.6f, 0}, 0.55f);
        light(GL_LIGHT1, new float[] {-0.6f, 0.4f, -0.7f, 0}, 0.15f);
        glEnable(GL_COLOR_MATERIAL);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, new float[] {0, 0, 0, 1});
    }

    private static void light(int light, float[] direction, float diffuse) {
        glEnable(light);
        glLightfv(light, GL_POSITION, direction);
        glLightfv(light, GL_AMBIENT, new float[] {0, 0, 0, 1});
        glLightfv(light, GL_DIFFUSE, new float[] {diffuse, diffuse, diffuse, 1});
        glLightfv(light, GL_SPECULAR, new float[] {0, 0, 0, 1});
    }

    private void drawBody(SceneBody b) {
        Prototype p = prototypes.get(b.prototype());
        if (p == null) {
            return;
        }
        Colour c = palette.of(p.name());
        glColor3d(c.r(), c.g(), c.b());
        if (b.deformed().isPresent()) {
            drawMembrane(b.deformed().get());
            return;
        }
        glPushMatrix();
        glMultMatrixf(Mat4.of(b.prototypePose()));
        for (GeometrySpec g : p.drawn()) {
            glPushMatrix();
            glMultMatrixf(Mat4.of(g.pose()));
            glCallList(list(g.shape()));
            glPopMatrix();
        }
        glPopMatrix();
    }

    /**
     * A soft body as it is now (issue 19): its membrane's triangles on the snapshot's node
     * positions (world frame, cm), each vertex with the area-weighted mean of its triangles'
     * normals so the deformed surface shades smoothly. Drawn immediately (the shape changes every
     * frame, so no display list).
     */
    private static void drawMembrane(TriangleMesh m) {
        double[] x = m.coordinates();
        int[] t = m.triangleIndices();
        double[] n = new double[x.length];
        for (int i = 0; i < t.length; i += 3) {
            int a = 3 * t[i];
            int b = 3 * t[i + 1];
            int c = 3 * t[i + 2];
            double ux = x[b] - x[a];
            double uy = x[b + 1] - x[a + 1];
            double uz = x[b + 2] - x[a + 2];
            double vx = x[c] - x[a];
            double vy = x[c + 1] - x[a + 1];
            double vz = x[c + 2] - x[a + 2];
            double nx = uy * vz - uz * vy; // twice the area times the unit normal
            double ny = uz * vx - ux * vz;
            double nz = ux * vy - uy * vx;
            for (int k : new int[] {a, b, c}) {
                n[k] += nx;
                n[k + 1] += ny;
                n[k + 2] += nz;
            }
        }
        glBegin(GL_TRIANGLES);
        for (int corner : t) {
            int k = 3 * corner;
            glNormal3d(n[k], n[k + 1], n[k + 2]); // GL_NORMALIZE is on
            glVertex3d(x[k], x[k + 1], x[k + 2]);
        }
        glEnd();
    }

    private void drawContacts(List<ContactPoint> contacts, boolean forces) {
        glDisable(GL_DEPTH_TEST);
        Colour red = Palette.CONTACT;
        glColor3d(red.r(), red.g(), red.b());
        if (contactList == 0) {
            contactList = compile(Tessellator.capsule(1, 0));
        }
        for (ContactPoint cp : contacts) {
            Vec3 p = cp.position();
            glPushMatrix();
            glTranslated(p.x(), p.y(), p.z());
            glScalef((float) CONTACT_RADIUS, (float) CONTACT_RADIUS, (float) CONTACT_RADIUS);
            glCallList(contactList);
            glPopMatrix();
        }
        if (forces) {
            Colour y = Palette.FORCE;
            glColor3d(y.r(), y.g(), y.b());
            glLineWidth(2);
            glBegin(GL_LINES);
            for (ContactPoint cp : contacts) {
                double len = Math.min(MAX_ARROW_CM, cp.force() / NEWTON * ARROW_CM_PER_NEWTON);
                Vec3 a = cp.position();
                Vec3 e = a.plus(cp.normal().times(len));
                glVertex3d(a.x(), a.y(), a.z());
                glVertex3d(e.x(), e.y(), e.z());
            }
            glEnd();
            glLineWidth(1);
        }
        glEnable(GL_DEPTH_TEST);
    }

    /**
     * The linearised friction cone at each contact point: 8 edges n + μ(cos θ t1 + sin θ t2) scaled
     * to {@value #CONE_CM} cm along the contact normal, and the ring joining their ends; μ is the
     * product of the two bodies' materials' friction, limited to 10, as the engine combines it.
     */
    private void drawCones(org.graspsim.sim.SceneSnapshot snapshot) {
        glDisable(GL_DEPTH_TEST);
        Colour c = Palette.FORCE;
        glColor3d(c.r(), c.g(), c.b());
        glLineWidth(1);
        for (ContactPoint cp : snapshot.contacts()) {
            double mu =
                    Math.min(10, friction(snapshot, cp.bodyA()) * friction(snapshot, cp.bodyB()));
            Vec3 n = cp.normal().length() > 0 ? cp.normal().normalized() : Vec3.Y;
            java.util.List<Vec3> edges =
                    org.graspsim.grasp.FrictionCone.edges(
                            n, mu, org.graspsim.grasp.FrictionCone.DEFAULT_EDGES);
            Vec3 a = cp.position();
            glBegin(GL_LINES);
            for (Vec3 e : edges) {
                Vec3 end = a.plus(e.times(CONE_CM / e.length()));
                glVertex3d(a.x(), a.y(), a.z());
                glVertex3d(end.x(), end.y(), end.z());
            }
            for (int j = 0; j < edges.size() && edges.size() > 1; j++) {
                Vec3 p = a.plus(edges.get(j).times(CONE_CM / edges.get(j).length()));
                Vec3 q = edges.get((j + 1) % edges.size());
                q = a.plus(q.times(CONE_CM / q.length()));
                glVertex3d(p.x(), p.y(), p.z());
                glVertex3d(q.x(), q.y(), q.z());
            }
            glEnd();
        }
        glEnable(GL_DEPTH_TEST);
    }

    private double friction(org.graspsim.sim.SceneSnapshot snapshot, String body) {
        return snapshot.body(body)
                .map(b -> prototypes.get(b.prototype()))
                .map(p -> p.material().friction())
                .orElse(0.0);
    }

    private int list(Shape shape) {
        Integer id = lists.get(shape);
        if (id == null) {
            id = compile(Tessellator.of(shape));
            lists.put(shape, id);
        }
        return id;
    }

    private static int compile(TriangleSoup soup) {
        float[] p = soup.positions();
        float[] n = soup.normals();
        int id = glGenLists(1);
        glNewList(id, GL_COMPILE);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < p.length; i += 3) {
            glNormal3f(n[i], n[i + 1], n[i + 2]);
            glVertex3f(p[i], p[i + 1], p[i + 2]);
        }
        glEnd();
        glEndList();
        return id;
    }

    /**
     * The number of display lists held (shapes tessellated so far, and the contact sphere).
     *
     * @return the count; 0 after {@link #close()}
     */
    int displayLists() {
        return lists.size() + (contactList != 0 ? 1 : 0);
    }

    /** Deletes the display lists; the context must still be current. Idempotent. */
    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        for (int id : lists.values()) {
            glDeleteLists(id, 1);
        }
        lists.clear();
        if (contactList != 0) {
            glDeleteLists(contactList, 1);
            contactList = 0;
        }
    }
}
