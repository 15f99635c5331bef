package org.graspsim.view;

import static org.lwjgl.glfw.GLFW.GLFW_KEY_A;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_C;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_D;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_DOWN;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_E;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_EQUAL;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_ESCAPE;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_F;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_KP_ADD;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_KP_SUBTRACT;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_LEFT;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_MINUS;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_N;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_O;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_Q;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_R;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_RIGHT;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_S;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_SPACE;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_T;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_TAB;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_UP;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_V;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_W;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_X;
import static org.lwjgl.glfw.GLFW.GLFW_MOD_SHIFT;
import static org.lwjgl.glfw.GLFW.GLFW_MOUSE_BUTTON_LEFT;

import java.util.List;
import java.util.Optional;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.graspsim.core.math.Vec3;
import org.graspsim.sim.Grab;
import org.graspsim.sim.SimulationRunner;

/**
 * What the mouse and keys do in the viewer window. The GLFW callbacks call these methods;
 * tests call them directly to script a session. Coordinates are window coordinates: x from the
 * left, y from the top.
 *
 * <p>Mouse: the left button on a dynamic body drags it in the image plane (thesis 6.7), on
 * anything else orbits the view; the right or middle button (or shift and the left) pans; the
 * wheel zooms. Keys: W A S D fly, Q E down and up, arrows orbit, + and - zoom, R resets the
 * view, TAB picks the view the keys move in split screen; V split screen, F wireframe, C contact
 * points, X force arrows, O rendering on or off; SPACE runs or pauses, N single-steps, T real
 * time on or off; ESC closes.
 */
public final class ViewerInput {
    /** Degrees of orbit per pixel of mouse motion. */
    static final double ORBIT_DEGREES_PER_PIXEL = 0.4;
    /** Degrees of orbit per arrow key press. */
    static final double ORBIT_KEY_DEGREES = 5;
    /** Fraction of the distance to the target flown per key press. */
    static final double FLY_FRACTION = 0.05;
    /** Zoom factor per wheel notch or key press. */
    static final double ZOOM_STEP = 0.9;
    private static final long PICK_TIMEOUT_MILLIS = 1000;
    private static final System.Logger LOG = System.getLogger(ViewerInput.class.getName());

    private final SimulationRunner runner;
    private final List<Camera> cameras;
    private volatile ViewOptions options;
    private int keyView;
    private boolean closeRequested;
    private Gesture gesture;
    private double lastX;
    private double lastY;
    private int windowWidth;
    private int windowHeight;

    /** What a held mouse button is doing. */
    private sealed interface Gesture {}

    private record Orbit(int view) implements Gesture {}

    private record Pan(int view) implements Gesture {}

    private record Drag(int view, Grab grab) implements Gesture {}

    ViewerInput(SimulationRunner runner, List<Camera> cameras, ViewOptions options, int width,
            int height) {
        this.runner = runner;
        this.cameras = cameras;
        this.options = options;
        resized(width, height);
    }

    /**
     * The window was resized.
     *
     * @param width window width, screen units
     * @param height window height
     */
    public void resized(int width, int height) {
        windowWidth = Math.max(1, width);
        windowHeight = Math.max(1, height);
    }

    /**
     * A mouse button went down.
     *
     * @param button the GLFW button
     * @param mods GLFW modifier bits
     * @param x window x
     * @param y window y
     */
    public void pressed(int button, int mods, double x, double y) {
        lastX = x;
        lastY = y;
        int view = viewAt(x);
        if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT) == 0) {
            Optional<Grab> grab = pick(view, x, y);
            gesture = grab.<Gesture>map(g -> new Drag(view, g)).orElse(new Orbit(view));
        } else {
            gesture = new Pan(view);
        }
    }

    /**
     * The mouse moved.
     *
     * @param x window x
     * @param y window y
     */
    public void moved(double x, double y) {
        double dx = x - lastX;
        double dy = y - lastY;
        lastX = x;
        lastY = y;
        if (gesture instanceof Orbit o) {
            cameras.get(o.view()).orbit(-dx * ORBIT_DEGREES_PER_PIXEL,
                    dy * ORBIT_DEGREES_PER_PIXEL);
        } else if (gesture instanceof Pan p) {
            cameras.get(p.view()).pan(dx / windowHeight, -dy / windowHeight);
        } else if (gesture instanceof Drag d) {
            runner.dragTo(dragTarget(d, x, y));
        }
    }

    /**
     * A mouse button went up: a dragged body is let go.
     *
     * @param button the GLFW button
     */
    public void released(int button) {
        if (gesture instanceof Drag) {
            runner.release();
        }
        gesture = null;
    }

    /**
     * The wheel turned.
     *
     * @param notches positive away from the user (zoom in)
     * @param x window x of the pointer
     */
    public void scrolled(double notches, double x) {
        cameras.get(viewAt(x)).zoom(Math.pow(ZOOM_STEP, notches));
    }

    /**
     * A key went down (or repeats).
     *
     * @param key the GLFW key
     */
    public void key(int key) {
        Camera c = cameras.get(keyView);
        double step = c.distance() * FLY_FRACTION;
        switch (key) {
            case GLFW_KEY_ESCAPE -> closeRequested = true;
            case GLFW_KEY_W -> c.fly(step, 0, 0);
            case GLFW_KEY_S -> c.fly(-step, 0, 0);
            case GLFW_KEY_A -> c.fly(0, -step, 0);
            case GLFW_KEY_D -> c.fly(0, step, 0);
            case GLFW_KEY_Q -> c.fly(0, 0, -step);
            case GLFW_KEY_E -> c.fly(0, 0, step);
            case GLFW_KEY_LEFT -> c.orbit(-ORBIT_KEY_DEGREES, 0);
            case GLFW_KEY_RIGHT -> c.orbit(ORBIT_KEY_DEGREES, 0);
            case GLFW_KEY_UP -> c.orbit(0, ORBIT_KEY_DEGREES);
            case GLFW_KEY_DOWN -> c.orbit(0, -ORBIT_KEY_DEGREES);
            case GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD -> c.zoom(ZOOM_STEP);
            case GLFW_KEY_MINUS, GLFW_KEY_KP_SUBTRACT -> c.zoom(1 / ZOOM_STEP);
            case GLFW_KEY_R -> c.reset();
            case GLFW_KEY_TAB -> keyView = options.split() ? 1 - keyView : 0;
            case GLFW_KEY_V -> {
                changeOptions(ViewOptions::toggleSplit);
                keyView = 0;
            }
            case GLFW_KEY_F -> changeOptions(ViewOptions::toggleWireframe);
            case GLFW_KEY_C -> changeOptions(ViewOptions::toggleContacts);
            case GLFW_KEY_X -> changeOptions(ViewOptions::toggleForces);
            case GLFW_KEY_O -> changeOptions(ViewOptions::toggleRendering);
            case GLFW_KEY_SPACE -> runner.setRunning(!runner.snapshot().status().running());
            case GLFW_KEY_N -> runner.stepOnce();
            case GLFW_KEY_T -> runner.setRealTime(!runner.snapshot().status().realTime());
            default -> {
                // other keys do nothing
            }
        }
    }

    /**
     * What is shown now.
     *
     * @return the options
     */
    public ViewOptions options() {
        return options;
    }

    /**
     * Changes the display options from any thread (the control panel); the next frame shows
     * them.
     *
     * @param change what to change
     */
    public synchronized void changeOptions(java.util.function.UnaryOperator<ViewOptions> change) {
        options = change.apply(options);
    }

    /**
     * Whether ESC asked to close the window.
     *
     * @return true once asked
     */
    public boolean closeRequested() {
        return closeRequested;
    }

    /**
     * The body being dragged.
     *
     * @return its name, while the left button holds one
     */
    public Optional<String> dragged() {
        return grab().map(Grab::body);
    }

    /**
     * The grab of the body being dragged.
     *
     * @return the grab, while the left button holds a body
     */
    public Optional<Grab> grab() {
        return gesture instanceof Drag d ? Optional.of(d.grab()) : Optional.empty();
    }

    /**
     * Where the held point is pulled to now.
     *
     * @return the target, world frame, cm, while a body is dragged
     */
    public Optional<Vec3> dragTarget() {
        return gesture instanceof Drag d ? Optional.of(dragTarget(d, lastX, lastY))
                : Optional.empty();
    }

    private int viewAt(double x) {
        int[][] v = SceneRenderer.viewports(options.split(), windowWidth, windowHeight);
        return v.length > 1 && x >= v[1][0] ? 1 : 0;
    }

    private Ray rayAt(int view, double x, double y) {
        int[] v = SceneRenderer.viewports(options.split(), windowWidth, windowHeight)[view];
        return cameras.get(view).ray(x - v[0], y, v[2], v[3]);
    }

    private Optional<Grab> pick(int view, double x, double y) {
        Ray r = rayAt(view, x, y);
        try {
            return runner.grab(r.origin(), r.at(Camera.FAR))
                    .get(PICK_TIMEOUT_MILLIS, TimeUnit.MILLISECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return Optional.empty();
        } catch (ExecutionException e) {
            LOG.log(System.Logger.Level.WARNING, "picking failed: " + e.getCause());
            return Optional.empty();
        } catch (TimeoutException e) {
            // the simulation thread is busy: treat the click as a view gesture
            return Optional.empty();
        }
    }

    private Vec3 dragTarget(Drag d, double x, double y) {
        Camera c = cameras.get(d.view());
        return c.onImagePlane(rayAt(d.view(), x, y), d.grab().point());
    }
}
