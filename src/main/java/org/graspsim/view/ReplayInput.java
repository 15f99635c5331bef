package org.graspsim.view;

import static org.lwjgl.glfw.GLFW.GLFW_KEY_A;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_C;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_D;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_DOWN;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_E;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_END;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_EQUAL;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_ESCAPE;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_F;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_HOME;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_KP_ADD;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_KP_SUBTRACT;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_LEFT;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_MINUS;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_PAGE_DOWN;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_PAGE_UP;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_Q;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_R;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_RIGHT;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_S;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_SPACE;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_TAB;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_UP;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_V;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_W;
import static org.lwjgl.glfw.GLFW.GLFW_KEY_X;
import static org.lwjgl.glfw.GLFW.GLFW_MOD_SHIFT;
import static org.lwjgl.glfw.GLFW.GLFW_MOUSE_BUTTON_LEFT;

import java.util.List;

/**
 * What the mouse and keys do in the replay window; the GLFW callbacks call these methods, tests
 * call them directly. Coordinates are window coordinates, y from the top.
 *
 * <p>The time slider is the bar along the bottom edge ({@link #BAR_HEIGHT} high): pressing or
 * dragging in it sets the time. Elsewhere the left button orbits, the right or middle button
 * (or shift and the left) pans, the wheel zooms. Keys: SPACE play/pause, LEFT and RIGHT one
 * frame back or on, PAGE UP and PAGE DOWN ten frames, HOME and END the first and last frame, UP
 * and DOWN twice or half the speed; W A S D Q E fly, + - zoom, R reset the view, TAB the view
 * the keys move; V split screen, F wireframe, C contacts, X force arrows; ESC closes.
 */
public final class ReplayInput {
    /** The time slider's height, screen units. */
    public static final int BAR_HEIGHT = 24;
    /** The slider's margin left and right, screen units. */
    public static final int BAR_MARGIN = 12;

    private final Playback playback;
    private final List<Camera> cameras;
    private ViewOptions options;
    private int keyView;
    private boolean closeRequested;
    private Gesture gesture;
    private double lastX;
    private double lastY;
    private int windowWidth;
    private int windowHeight;

    private enum Gesture { ORBIT, PAN, SCRUB }

    private int gestureView;

    ReplayInput(Playback playback, List<Camera> cameras, ViewOptions options, int width,
            int height) {
        this.playback = playback;
        this.cameras = cameras;
        this.options = options;
        resized(width, height);
    }

    /**
     * The window was resized.
     *
     * @param width screen units
     * @param height screen units
     */
    public void resized(int width, int height) {
        windowWidth = Math.max(1, width);
        windowHeight = Math.max(1, height);
    }

    /**
     * Whether a window point is on the time slider.
     *
     * @param y window y
     * @return true in the bottom bar
     */
    public boolean onSlider(double y) {
        return y >= windowHeight - BAR_HEIGHT;
    }

    /**
     * The window x of a slider fraction.
     *
     * @param fraction 0 .. 1
     * @return window x
     */
    public double sliderX(double fraction) {
        return BAR_MARGIN + fraction * Math.max(1, windowWidth - 2 * BAR_MARGIN);
    }

    private void scrubTo(double x) {
        playback.seekFraction((x - BAR_MARGIN) / Math.max(1, windowWidth - 2 * BAR_MARGIN));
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
        gestureView = viewAt(x);
        if (button == GLFW_MOUSE_BUTTON_LEFT && onSlider(y)) {
            gesture = Gesture.SCRUB;
            scrubTo(x);
        } else if (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT) == 0) {
            gesture = Gesture.ORBIT;
        } else {
            gesture = Gesture.PAN;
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
        if (gesture == Gesture.SCRUB) {
            scrubTo(x);
        } else if (gesture == Gesture.ORBIT) {
            cameras.get(gestureView).orbit(-dx * ViewerInput.ORBIT_DEGREES_PER_PIXEL,
                    dy * ViewerInput.ORBIT_DEGREES_PER_PIXEL);
        } else if (gesture == Gesture.PAN) {
            cameras.get(gestureView).pan(dx / windowHeight, -dy / windowHeight);
        }
    }

    /**
     * A mouse button went up.
     *
     * @param button the GLFW button
     */
    public void released(int button) {
        gesture = null;
    }

    /**
     * The wheel turned.
     *
     * @param notches positive away from the user (zoom in)
     * @param x window x
     */
    public void scrolled(double notches, double x) {
        cameras.get(viewAt(x)).zoom(Math.pow(ViewerInput.ZOOM_STEP, notches));
    }

    /**
     * A key went down (or repeats).
     *
     * @param key the GLFW key
     */
    public void key(int key) {
        Camera c = cameras.get(keyView);
        double step = c.distance() * ViewerInput.FLY_FRACTION;
        switch (key) {
            case GLFW_KEY_ESCAPE -> closeRequested = true;
            case GLFW_KEY_SPACE -> playback.togglePlaying();
            case GLFW_KEY_LEFT -> playback.stepFrames(-1);
            case GLFW_KEY_RIGHT -> playback.stepFrames(1);
            case GLFW_KEY_PAGE_UP -> playback.stepFrames(-10);
            case GLFW_KEY_PAGE_DOWN -> playback.stepFrames(10);
            case GLFW_KEY_HOME -> playback.seekFraction(0);
            case GLFW_KEY_END -> playback.seekFraction(1);
            case GLFW_KEY_UP -> playback.scaleSpeed(2);
            case GLFW_KEY_DOWN -> playback.scaleSpeed(0.5);
            case GLFW_KEY_W -> c.fly(step, 0, 0);
            case GLFW_KEY_S -> c.fly(-step, 0, 0);
            case GLFW_KEY_A -> c.fly(0, -step, 0);
            case GLFW_KEY_D -> c.fly(0, step, 0);
            case GLFW_KEY_Q -> c.fly(0, 0, -step);
            case GLFW_KEY_E -> c.fly(0, 0, step);
            case GLFW_KEY_EQUAL, GLFW_KEY_KP_ADD -> c.zoom(ViewerInput.ZOOM_STEP);
            case GLFW_KEY_MINUS, GLFW_KEY_KP_SUBTRACT -> c.zoom(1 / ViewerInput.ZOOM_STEP);
            case GLFW_KEY_R -> c.reset();
            case GLFW_KEY_TAB -> keyView = options.split() ? 1 - keyView : 0;
            case GLFW_KEY_V -> {
                options = options.toggleSplit();
                keyView = 0;
            }
            case GLFW_KEY_F -> options = options.toggleWireframe();
            case GLFW_KEY_C -> options = options.toggleContacts();
            case GLFW_KEY_X -> options = options.toggleForces();
            default -> {
                // other keys do nothing
            }
        }
    }

    private int viewAt(double x) {
        int[][] v = SceneRenderer.viewports(options.split(), windowWidth, windowHeight);
        return v.length > 1 && x >= v[1][0] ? 1 : 0;
    }

    /**
     * What is shown.
     *
     * @return the options
     */
    public ViewOptions options() {
        return options;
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
     * The replay clock.
     *
     * @return the playback
     */
    public Playback playback() {
        return playback;
    }
}
