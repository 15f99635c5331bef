package org.graspsim.view;

import static org.lwjgl.glfw.GLFW.GLFW_PRESS;
import static org.lwjgl.glfw.GLFW.GLFW_RELEASE;
import static org.lwjgl.glfw.GLFW.GLFW_REPEAT;
import static org.lwjgl.glfw.GLFW.glfwGetFramebufferSize;
import static org.lwjgl.glfw.GLFW.glfwGetWindowSize;
import static org.lwjgl.glfw.GLFW.glfwPollEvents;
import static org.lwjgl.glfw.GLFW.glfwSetCursorPosCallback;
import static org.lwjgl.glfw.GLFW.glfwSetKeyCallback;
import static org.lwjgl.glfw.GLFW.glfwSetMouseButtonCallback;
import static org.lwjgl.glfw.GLFW.glfwSetScrollCallback;
import static org.lwjgl.glfw.GLFW.glfwSetWindowShouldClose;
import static org.lwjgl.glfw.GLFW.glfwSetWindowSizeCallback;
import static org.lwjgl.glfw.GLFW.glfwSetWindowTitle;
import static org.lwjgl.glfw.GLFW.glfwSwapBuffers;
import static org.lwjgl.glfw.GLFW.glfwSwapInterval;
import static org.lwjgl.glfw.GLFW.glfwWaitEventsTimeout;
import static org.lwjgl.glfw.GLFW.glfwWindowShouldClose;
import static org.lwjgl.opengl.GL11.GL_COLOR_BUFFER_BIT;
import static org.lwjgl.opengl.GL11.glClear;
import static org.lwjgl.opengl.GL11.glClearColor;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.graspsim.sim.SceneSnapshot;
import org.graspsim.sim.SimulationRunner;
import org.graspsim.world.AssembledWorld;
import org.lwjgl.glfw.Callbacks;
import org.lwjgl.system.MemoryStack;

/**
 * The 3D output window (thesis 4.1.8, 6.7): draws the latest snapshot a
 * {@link SimulationRunner} published, about 60 times a second, and turns mouse and keys into
 * camera moves and runner commands ({@link ViewerInput}). It sees snapshots and sends
 * commands, nothing else. The window title is the status line: simulated time, real-time
 * factor, steps per second, contacts, and the failure that stopped the simulation, if any.
 *
 * <p>Create, run and close it on one thread (GLFW's rule).
 */
public final class Viewer implements AutoCloseable {
    /** Frames per second the viewer aims at. */
    public static final double FRAME_RATE = 60;
    /** How often the title (status line) changes, per second. */
    private static final double TITLE_RATE = 4;
    /** Frames per second while rendering is off. */
    private static final double IDLE_RATE = 10;

    private final GlfwSession glfw;
    private final SceneRenderer renderer;
    private final SimulationRunner runner;
    private final List<Camera> cameras = new ArrayList<>();
    private final ViewerInput input;
    private final String name;
    private long lastTitleNanos;
    private boolean closed;

    private Viewer(GlfwSession glfw, AssembledWorld world, SimulationRunner runner,
            ViewOptions options, String name, int width, int height) {
        this.glfw = glfw;
        this.runner = runner;
        this.name = name;
        this.renderer = new SceneRenderer(world);
        Camera first = Camera.of(world.config().camera());
        cameras.add(first);
        cameras.add(first.turned(90));
        this.input = new ViewerInput(runner, cameras, options, width, height);
        installCallbacks();
    }

    /**
     * Opens the window.
     *
     * @param world the world the runner simulates (for the bodies' shapes, colours, camera)
     * @param runner the runner to show and command
     * @param options what to show at first
     * @param name the world's name for the title
     * @param width window width, screen units
     * @param height window height
     * @param visible false for a hidden window (tests)
     * @return the open viewer
     * @throws DisplayUnavailableException when there is no display
     */
    public static Viewer open(AssembledWorld world, SimulationRunner runner, ViewOptions options,
            String name, int width, int height, boolean visible) {
        GlfwSession glfw = GlfwSession.open(width, height, "graspsim: " + name, visible, 4);
        try {
            glfwSwapInterval(1);
            return new Viewer(glfw, world, runner, options, name, width, height);
        } catch (RuntimeException e) {
            glfw.close();
            throw e;
        }
    }

    private void installCallbacks() {
        long w = glfw.window();
        glfwSetKeyCallback(w, (win, key, scancode, action, mods) -> {
            if (action == GLFW_PRESS || action == GLFW_REPEAT) {
                input.key(key);
            }
        });
        glfwSetMouseButtonCallback(w, (win, button, action, mods) -> {
            double[] x = new double[1];
            double[] y = new double[1];
            org.lwjgl.glfw.GLFW.glfwGetCursorPos(win, x, y);
            if (action == GLFW_PRESS) {
                input.pressed(button, mods, x[0], y[0]);
            } else if (action == GLFW_RELEASE) {
                input.released(button);
            }
        });
        glfwSetCursorPosCallback(w, (win, x, y) -> input.moved(x, y));
        glfwSetScrollCallback(w, (win, dx, dy) -> {
            double[] x = new double[1];
            double[] y = new double[1];
            org.lwjgl.glfw.GLFW.glfwGetCursorPos(win, x, y);
            input.scrolled(dy, x[0]);
        });
        glfwSetWindowSizeCallback(w, (win, width, height) -> input.resized(width, height));
    }

    /** Shows frames until the window is closed (its close button or ESC). */
    public void run() {
        while (frame()) {
            // each frame waits for its turn
        }
    }

    /**
     * Handles events and draws one frame, waiting so that frames come at about
     * {@value #FRAME_RATE} per second ({@value #IDLE_RATE} while rendering is off).
     *
     * @return false when the window should close
     */
    public boolean frame() {
        long start = System.nanoTime();
        SceneSnapshot s = runner.snapshot();
        ViewOptions options = input.options();
        int[] fb = framebufferSize();
        if (options.rendering()) {
            renderer.render(s, cameras, fb[0], fb[1], options);
        } else {
            glClearColor(0.05f, 0.05f, 0.05f, 1);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        glfwSwapBuffers(glfw.window());
        updateTitle(s, options, start);
        double rate = options.rendering() ? FRAME_RATE : IDLE_RATE;
        double left = 1 / rate - (System.nanoTime() - start) / 1e9;
        if (left > 0) {
            glfwWaitEventsTimeout(left);
        } else {
            glfwPollEvents();
        }
        if (input.closeRequested()) {
            glfwSetWindowShouldClose(glfw.window(), true);
        }
        return !glfwWindowShouldClose(glfw.window());
    }

    private int[] framebufferSize() {
        try (MemoryStack stack = MemoryStack.stackPush()) {
            var w = stack.mallocInt(1);
            var h = stack.mallocInt(1);
            glfwGetFramebufferSize(glfw.window(), w, h);
            return new int[] {Math.max(1, w.get(0)), Math.max(1, h.get(0))};
        }
    }

    /**
     * The window's size in screen units (what mouse coordinates refer to).
     *
     * @return {width, height}
     */
    public int[] windowSize() {
        try (MemoryStack stack = MemoryStack.stackPush()) {
            var w = stack.mallocInt(1);
            var h = stack.mallocInt(1);
            glfwGetWindowSize(glfw.window(), w, h);
            return new int[] {w.get(0), h.get(0)};
        }
    }

    private void updateTitle(SceneSnapshot s, ViewOptions options, long now) {
        if (now - lastTitleNanos < 1e9 / TITLE_RATE) {
            return;
        }
        lastTitleNanos = now;
        glfwSetWindowTitle(glfw.window(), statusLine(name, s, options));
    }

    /**
     * The status line: world, simulated time, real-time factor, steps per second, contacts,
     * and the state.
     *
     * @param name the world's name
     * @param s the snapshot
     * @param options what is shown
     * @return e.g. {@code graspsim: default.xml | t = 1.250 s | 1.00x real time | 500 steps/s
     *     | 14 contacts}
     */
    public static String statusLine(String name, SceneSnapshot s, ViewOptions options) {
        StringBuilder b = new StringBuilder("graspsim: ").append(name);
        b.append(String.format(Locale.ROOT, " | t = %.3f s | %.2fx real time | %.0f steps/s"
                + " | %d contacts", s.time(), s.status().realTimeFactor(),
                s.status().stepsPerSecond(), s.contacts().size()));
        if (s.failure().isPresent()) {
            b.append(" | STOPPED: ").append(s.failure().get());
        } else if (!s.status().running()) {
            b.append(" | paused");
        } else if (!s.status().realTime()) {
            b.append(" | as fast as possible");
        }
        if (!options.rendering()) {
            b.append(" | rendering off (O)");
        }
        return b.toString();
    }

    /**
     * The mouse and key handling (to script a session in tests).
     *
     * @return the input
     */
    public ViewerInput input() {
        return input;
    }

    /**
     * A view's camera.
     *
     * @param view 0, or 1 for the right view of split screen
     * @return the camera (mutable view state of this thread)
     */
    public Camera camera(int view) {
        return cameras.get(view);
    }

    /**
     * Whether the window is open.
     *
     * @return false after {@link #close()}
     */
    public boolean isOpen() {
        return !closed;
    }

    /**
     * The number of display lists held.
     *
     * @return the count; 0 after {@link #close()}
     */
    public int displayLists() {
        return renderer.displayLists();
    }

    /** Closes the window, frees its display lists and callbacks and terminates GLFW. */
    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        if (glfw.isOpen()) {
            renderer.close();
            Callbacks.glfwFreeCallbacks(glfw.window());
        }
        glfw.close();
    }
}
