package org.graspsim.app;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.physics.PhysicsJoint;
import org.graspsim.physics.PhysicsWorld;
import org.graspsim.record.StateReport;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.sim.StartOverlaps;
import org.graspsim.world.AssembledWorld;
import org.graspsim.world.ConnectorSpec;
import org.graspsim.world.JointNames;
import org.graspsim.world.JointPlan;
import org.graspsim.world.WorldLoader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code graspsim check WORLD.xml}: validate and build a world without running it. */
@Command(
        name = "check",
        mixinStandardHelpOptions = true,
        description = {
            "Validates a world file and builds it without running it, then prints"
                    + " what was built: bodies (mass, centre of mass), joints, connectors.",
            "Exit code 0 when the world is valid, 2 with every error as file:line:column."
        })
final class CheckCommand implements Callable<Integer> {
    @picocli.CommandLine.Mixin private EngineOption engine = new EngineOption();

    @Parameters(index = "0", paramLabel = "WORLD.xml", description = "the world file")
    private Path world;

    @Option(
            names = "--report",
            paramLabel = "FILE",
            description = "also write the XML report of the initial state")
    private Path report;

    @Spec private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        OutputPaths.check(report, "--report");
        long start = System.nanoTime();
        AssembledWorld w = WorldLoader.load(world);
        SimulatedWorld sw = SimulatedWorld.of(engine.apply(w));
        PhysicsWorld physics = sw.physics();
        double seconds = (System.nanoTime() - start) / 1e9;
        PrintWriter out = spec.commandLine().getOut();
        print(out, w, physics);
        printMuscles(out, sw);
        out.printf(
                Locale.ROOT,
                "world %s is valid: %d bodies, %d joints, %d devices"
                        + " (loaded and built in %.3f s on the %s engine, solver %s)%n",
                world,
                physics.bodies().size(),
                physics.joints().size(),
                w.devices().size(),
                seconds,
                physics.engine(),
                w.config().solver().solver());
        // check never steps its world: one collision pass gives every overlap at load
        List<StartOverlaps.Overlap> overlaps = StartOverlaps.find(physics, 0);
        out.println(deepest(overlaps));
        double threshold = w.config().divergence().overlap();
        List<StartOverlaps.Overlap> deep =
                overlaps.stream().filter(o -> o.depth() > threshold).toList();
        if (!deep.isEmpty()) {
            out.printf(
                    Locale.ROOT,
                    "start overlaps deeper than %.3g cm (the first steps push"
                            + " these bodies apart, often explosively):%n",
                    threshold);
            deep.forEach(o -> out.println("  " + o));
        }
        if (report != null) {
            StateReport.write(sw, world.toString(), report);
            out.println("report written to " + report);
        }
        return Main.OK;
    }

    /**
     * The line about the deepest initial overlap of any two bodies.
     *
     * @param overlaps every overlapping pair at load, deepest first
     * @return e.g. "deepest initial overlap: 1.234 mm between hand/ff/distal and object"
     */
    static String deepest(List<StartOverlaps.Overlap> overlaps) {
        return overlaps.stream()
                .findFirst()
                .map(
                        o ->
                                String.format(
                                        Locale.ROOT,
                                        "deepest initial overlap: %.3f mm between %s and %s",
                                        o.depth() * 10,
                                        o.bodyA(),
                                        o.bodyB()))
                .orElse("deepest initial overlap: none (no two bodies" + " overlap at load)");
    }

    static void print(PrintWriter out, AssembledWorld w, PhysicsWorld physics) {
        out.println("bodies (mass g; centre of mass in the world, cm):");
        for (PhysicsBody b : physics.bodies().values()) {
            Vec3 c = b.pose().position();
            out.printf(
                    Locale.ROOT,
                    "  %-28s %-22s %9s  (%.2f, %.2f, %.2f)%s%s%n",
                    b.name(),
                    b.plan().prototype().name(),
                    b.isStatic()
                            ? "static"
                            : String.format(Locale.ROOT, "%.1f g", b.massProperties().mass()),
                    c.x(),
                    c.y(),
                    c.z(),
                    contactFriction(b),
                    connectors(w, b));
            softBody(out, b);
            for (org.graspsim.physics.MeshInfo m : b.meshes()) {
                out.printf(
                        Locale.ROOT,
                        "      mesh %s: %d vertices, %d triangles%s, %s%s%s"
                                + " (read and prepared in %.3f s)%n",
                        m.file(),
                        m.vertices(),
                        m.triangles(),
                        m.degenerate() > 0 ? " (" + m.degenerate() + " degenerate dropped)" : "",
                        m.collision().equals("hull")
                                ? "convex hull of " + m.hullPoints() + " points"
                                : m.collision(),
                        m.chosenAutomatically() ? " (chosen by the convexity test)" : "",
                        m.surfaceMethod()
                                ? ", open mesh: mass properties by the surface method"
                                : "",
                        m.prepareSeconds());
                m.warnings().forEach(pr -> out.println("      warning: " + pr));
            }
        }
        if (!physics.joints().isEmpty()) {
            out.println("joints (limits in degrees or cm; Shadow Hand joints with Shadow's name):");
        }
        printJoints(out, physics);
        printDevices(out, w);
    }

    private static void printDevices(PrintWriter out, AssembledWorld w) {
        if (w.devices().isEmpty()) {
            return;
        }
        out.println("devices:");
        for (org.graspsim.world.DevicePlan d : w.devices()) {
            java.util.List<String> refs = new java.util.ArrayList<>();
            d.joints().forEach((k, v) -> refs.add(k + " " + v));
            d.devices().forEach((k, v) -> refs.add(k + " " + v));
            out.printf(
                    Locale.ROOT,
                    "  %-28s %-10s %-14s %s%n",
                    d.name(),
                    d.spec().kind().name().toLowerCase(Locale.ROOT),
                    d.spec().type(),
                    String.join(", ", refs));
        }
    }

    /**
     * Every muscle actuator's parameters as the running world uses them, defaults included, in the
     * world file's units (issue 19; docs/world-format.md, "Pneumatic muscles").
     */
    static void printMuscles(PrintWriter out, SimulatedWorld sw) {
        sw.devices()
                .actuators()
                .forEach(
                        (name, a) -> {
                            if (a instanceof org.graspsim.sim.devices.MuscleActuator m) {
                                out.println("  " + name + ": " + muscleLine(m.settings()));
                            }
                        });
    }

    /** A muscle pair's parameters in the world file's element names and units. */
    static String muscleLine(org.graspsim.sim.devices.MuscleActuator.MuscleSettings s) {
        StringBuilder b = new StringBuilder("muscles");
        for (var v : s.fileValues()) {
            b.append(' ')
                    .append(v.name())
                    .append(' ')
                    .append(String.format(Locale.ROOT, "%.4g", v.value()));
            if (!v.unit().isEmpty()) {
                b.append(' ').append(v.unit());
            }
        }
        return b.toString();
    }

    private static void printJoints(PrintWriter out, PhysicsWorld physics) {
        for (PhysicsJoint j : physics.joints().values()) {
            JointPlan p = j.plan();
            Vec3 a = p.axis();
            String name =
                    j.name() + JointNames.shadowName(j.name()).map(n -> " (" + n + ")").orElse("");
            out.printf(
                    Locale.ROOT,
                    "  %-28s %-6s %s -> %s, axis (%.3f, %.3f, %.3f)%s%s%n",
                    name,
                    p.type().xmlName(),
                    p.parentBody(),
                    p.childBody(),
                    a.x(),
                    a.y(),
                    a.z(),
                    p.limit()
                            .map(
                                    l ->
                                            String.format(
                                                    Locale.ROOT,
                                                    ", limits %.1f .. %.1f",
                                                    l.lower(),
                                                    l.upper()))
                            .orElse(""),
                    friction(p));
        }
    }

    /**
     * Static and kinetic friction of a body when they differ, torsional and rolling friction when
     * it has them (issue 19), else empty.
     */
    private static String contactFriction(PhysicsBody b) {
        var m = b.plan().prototype().material();
        String out =
                m.hasKineticFriction()
                        ? String.format(
                                Locale.ROOT,
                                "  friction static %s kinetic %s",
                                m.friction(),
                                m.kineticFriction())
                        : "";
        return out
                + (m.hasTorque()
                        ? String.format(
                                Locale.ROOT,
                                "  torsional %s cm rolling %s cm",
                                m.torsionalFriction(),
                                m.rollingFriction())
                        : "");
    }

    /** A soft body's line (issue 19): its membrane and parameters; nothing for rigid ones. */
    private static void softBody(PrintWriter out, PhysicsBody b) {
        var spec =
                b.plan().prototype().geometries().stream()
                        .flatMap(g -> g.soft().stream())
                        .findFirst();
        var mesh = b.deformedMesh();
        if (spec.isEmpty() || mesh.isEmpty()) {
            return;
        }
        var s = spec.get();
        out.printf(
                Locale.ROOT,
                "      soft body: %d nodes, %d triangles, volume %.2f cm³;"
                        + " pressure %s kPa, stiffness %s, damping %s, volume conservation %s,"
                        + " %d iterations%n",
                mesh.get().vertexCount(),
                mesh.get().triangleCount(),
                b.softVolume().orElse(Double.NaN),
                s.pressure(),
                s.stiffness(),
                s.damping(),
                s.volume(),
                s.iterations());
    }

    /** The joint friction part of a joint's line (issue 19), empty when it has none. */
    private static String friction(JointPlan p) {
        return p.friction().isNone()
                ? ""
                : String.format(
                        Locale.ROOT,
                        ", friction coulomb %s N·m viscous %s N·m·s/rad",
                        p.friction().coulomb(),
                        p.friction().viscous());
    }

    private static String connectors(AssembledWorld w, PhysicsBody b) {
        StringBuilder s = new StringBuilder();
        for (ConnectorSpec c : b.plan().prototype().connectors()) {
            if (c.isExport()) {
                continue;
            }
            boolean used =
                    w.joints().stream()
                            .anyMatch(
                                    j ->
                                            j.parentBody().equals(b.name())
                                                    && j.parentConnector().equals(c.name()));
            s.append(s.length() == 0 ? "  connectors: " : ", ")
                    .append(c.name())
                    .append(used ? "" : " (free)");
        }
        return s.toString();
    }
}
