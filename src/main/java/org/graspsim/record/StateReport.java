package org.graspsim.record;

import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import javax.xml.stream.XMLOutputFactory;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamWriter;
import org.graspsim.core.math.Pose;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;
import org.graspsim.physics.BodyMass;
import org.graspsim.physics.MeshInfo;
import org.graspsim.physics.PhysicsBody;
import org.graspsim.physics.PhysicsJoint;
import org.graspsim.sim.SimulatedWorld;
import org.graspsim.sim.Simulator;
import org.graspsim.sim.devices.ControllerBinding;
import org.graspsim.sim.devices.SensorDevice;
import org.graspsim.world.JointNames;
import org.graspsim.world.JointType;
import org.graspsim.world.Material;

/**
 * Writes the machine-readable XML report of a simulator's current state ({@code --report}).
 *
 * <pre>{@code
 * <report world="worlds/default.xml" time="2.0" steps="1000" timestep="0.002" iterations="80">
 *   <body name="cube" static="false" mass="20.0" x=".." y=".." z=".."
 *         qw=".." qx=".." qy=".." qz=".." comx=".." comy=".." comz=".."
 *         ixx=".." iyy=".." izz=".." vx=".." vy=".." vz=".." wx=".." wy=".." wz=".."/>
 *   <body name="hand/ff/distal" ...>
 *     <mesh file="distal.obj" vertices=".." triangles=".." degenerate="0" collision="hull"
 *           auto="true" hullpoints="64" hulltolerance=".." method="solid"/>
 *   </body>
 *   <joint name="hand/ff/J2" shadow="FFJ2" type="hinge" parent=".." child=".." angle=".." lower=".." upper=".."/>
 *   <sensor name="hand/ff/J2angle" type="jointangle" value=".."/>
 *   <controller name="hand/ff/J2pid" setpoint=".." output=".." enabled="true"/>
 * </report>
 * }</pre>
 *
 * <ul>
 *   <li>mass: g; x, y, z: the centre of mass in world coordinates, cm; qw..qz: the orientation of
 *       the body frame (at the centre of mass, along the principal axes of inertia);
 *   <li>comx, comy, comz: the centre of mass in the prototype's own frame, cm;
 *   <li>ixx, iyy, izz: the principal moments of inertia about the centre of mass, g·cm², about the
 *       body frame's axes; for a single primitive the body frame is the primitive's own;
 *   <li>vx..vz: centre-of-mass velocity, cm/s; wx..wz: angular velocity, rad/s, world frame;
 *   <li>mesh: the vertex and triangle counts, the degenerate triangles dropped, the collision shape
 *       ("hull", "concave-gimpact" for dynamic, "concave-bvh" for static bodies), whether {@code
 *       collision="auto"} chose it, the simplified hull's point count and tolerance (cm), and
 *       whether the mass properties used the thesis's surface method (an open mesh);
 *   <li>joint angle: degrees for hinges, cm for sliders (0 for fixed and ball joints); lower and
 *       upper are the limits in the same unit, present only when the joint has limits;
 *   <li>sensor value: degrees, deg/s, cm, or N for tactile sensors (after conditioning); a tactile
 *       array's values as a space-separated list, one per taxel; a coupling's value (type sum: the
 *       angle sum in degrees; ratio: the slave's deviation in degrees);
 *   <li>controller setpoint in the sensor's unit, output in the actuator's (deg/s for a dynamic
 *       motor).
 * </ul>
 *
 * Numbers are written with {@link Double#toString} (lossless for the floats JBullet holds).
 */
public final class StateReport {
    private StateReport() {}

    /**
     * Writes the report.
     *
     * @param sim the simulated world (read on the calling thread, which must own it)
     * @param worldName the world file as named by the user
     * @param file where to write
     * @throws UncheckedIOException if the file cannot be written
     */
    public static void write(SimulatedWorld sim, String worldName, Path file) {
        try (OutputStream out = Files.newOutputStream(file)) {
            write(sim, worldName, out);
        } catch (IOException e) {
            throw new UncheckedIOException(
                    "cannot write report " + file + ": " + e.getMessage(), e);
        }
    }

    /**
     * Writes the report to a stream (left open).
     *
     * @param world the simulated world
     * @param worldName the world file as named by the user
     * @param out the stream
     */
    public static void write(SimulatedWorld world, String worldName, OutputStream out) {
        Simulator sim = world.simulator();
        try {
            XMLStreamWriter w = XMLOutputFactory.newFactory().createXMLStreamWriter(out, "UTF-8");
            w.writeStartDocument("UTF-8", "1.0");
            w.writeCharacters("\n");
            w.writeStartElement("report");
            w.writeAttribute("world", worldName);
            w.writeAttribute("engine", sim.physics().engine().xmlName());
            w.writeAttribute("time", num(sim.time()));
            w.writeAttribute("steps", Long.toString(sim.steps()));
            w.writeAttribute("timestep", num(sim.timestep()));
            w.writeAttribute("iterations", Integer.toString(sim.iterations()));
            w.writeCharacters("\n");
            for (PhysicsBody b : sim.physics().bodies().values()) {
                writeBody(w, b);
            }
            for (PhysicsJoint j : sim.physics().joints().values()) {
                writeJoint(w, j);
            }
            for (SensorDevice s : world.devices().sensors().values()) {
                if (!(s instanceof ControllerBinding)) {
                    writeSensor(w, s);
                }
            }
            for (ControllerBinding c : world.devices().controllers().values()) {
                writeController(w, c);
            }
            for (var a : world.devices().actuators().values()) {
                if (a instanceof org.graspsim.sim.devices.MuscleActuator m) {
                    writeMuscle(w, m);
                }
            }
            w.writeEndElement();
            w.writeCharacters("\n");
            w.writeEndDocument();
            w.flush();
        } catch (XMLStreamException e) {
            throw new UncheckedIOException(new IOException("cannot write report", e));
        }
    }

    private static void writeBody(XMLStreamWriter w, PhysicsBody b) throws XMLStreamException {
        Pose pose = b.pose();
        BodyMass m = b.massProperties();
        Vec3 inertia = b.isStatic() ? Vec3.ZERO : principal(b);
        Vec3 com = b.bodyFrameInPrototype().position();
        Quat q = pose.rotation().canonical();
        Vec3 v = b.linearVelocity();
        Vec3 omega = b.angularVelocity();
        w.writeCharacters("  ");
        if (b.meshes().isEmpty()) {
            w.writeEmptyElement("body");
        } else {
            w.writeStartElement("body");
        }
        w.writeAttribute("name", b.name());
        w.writeAttribute("static", Boolean.toString(b.isStatic()));
        w.writeAttribute("mass", num(b.isStatic() ? 0 : m.mass()));
        vec(w, "", pose.position());
        w.writeAttribute("qw", num(q.w()));
        w.writeAttribute("qx", num(q.x()));
        w.writeAttribute("qy", num(q.y()));
        w.writeAttribute("qz", num(q.z()));
        vec(w, "com", com);
        w.writeAttribute("ixx", num(inertia.x()));
        w.writeAttribute("iyy", num(inertia.y()));
        w.writeAttribute("izz", num(inertia.z()));
        vec(w, "v", v);
        w.writeAttribute("wx", num(omega.x()));
        w.writeAttribute("wy", num(omega.y()));
        w.writeAttribute("wz", num(omega.z()));
        friction(w, b.plan().prototype().material());
        if (!b.meshes().isEmpty()) {
            for (MeshInfo mesh : b.meshes()) {
                w.writeCharacters("\n    ");
                w.writeEmptyElement("mesh");
                w.writeAttribute("file", mesh.file().toString());
                w.writeAttribute("vertices", Integer.toString(mesh.vertices()));
                w.writeAttribute("triangles", Integer.toString(mesh.triangles()));
                w.writeAttribute("degenerate", Integer.toString(mesh.degenerate()));
                w.writeAttribute("collision", mesh.collision());
                w.writeAttribute("auto", Boolean.toString(mesh.chosenAutomatically()));
                w.writeAttribute("hullpoints", Integer.toString(mesh.hullPoints()));
                w.writeAttribute("hulltolerance", num(mesh.hullTolerance()));
                w.writeAttribute("method", mesh.surfaceMethod() ? "surface" : "solid");
            }
            w.writeCharacters("\n  ");
            w.writeEndElement();
        }
        w.writeCharacters("\n");
    }

    /**
     * Issue 19's contact friction, only where a body has it (so other reports stay as they were):
     * {@code static kinetic} coefficients when they differ, {@code torsional rolling} lengths (cm)
     * when either is above 0.
     */
    private static void friction(XMLStreamWriter w, Material m) throws XMLStreamException {
        if (m.hasKineticFriction()) {
            w.writeAttribute("frictionstatic", num(m.friction()));
            w.writeAttribute("frictionkinetic", num(m.kineticFriction()));
        }
        if (m.hasTorque()) {
            w.writeAttribute("torsional", num(m.torsionalFriction()));
            w.writeAttribute("rolling", num(m.rollingFriction()));
        }
    }

    /** The inertia about the body frame's axes (the frame JBullet uses). */
    private static Vec3 principal(PhysicsBody b) {
        BodyMass m = b.massProperties();
        Quat r = b.bodyFrameInPrototype().rotation();
        org.graspsim.core.math.Mat3 rm = r.toMatrix();
        org.graspsim.core.math.Mat3 local = rm.transpose().times(m.inertia()).times(rm);
        return new Vec3(local.m00(), local.m11(), local.m22());
    }

    private static void writeJoint(XMLStreamWriter w, PhysicsJoint j) throws XMLStreamException {
        w.writeCharacters("  ");
        w.writeEmptyElement("joint");
        w.writeAttribute("name", j.name());
        Optional<String> shadow = JointNames.shadowName(j.name());
        if (shadow.isPresent()) {
            w.writeAttribute("shadow", shadow.get());
        }
        w.writeAttribute("type", j.type().xmlName());
        w.writeAttribute("parent", j.parent().name());
        w.writeAttribute("child", j.child().name());
        double value = j.type() == JointType.HINGE ? Math.toDegrees(j.angle()) : j.position();
        w.writeAttribute("angle", num(value));
        if (j.plan().limit().isPresent()) {
            w.writeAttribute("lower", num(j.plan().limit().get().lower()));
            w.writeAttribute("upper", num(j.plan().limit().get().upper()));
        }
        if (!j.plan().friction().isNone()) { // issue 19's joint friction, only where set
            w.writeAttribute("coulomb", num(j.plan().friction().coulomb()));
            w.writeAttribute("viscous", num(j.plan().friction().viscous()));
        }
        w.writeCharacters("\n");
    }

    private static void writeSensor(XMLStreamWriter w, SensorDevice s) throws XMLStreamException {
        w.writeCharacters("  ");
        w.writeEmptyElement("sensor");
        w.writeAttribute("name", s.name());
        w.writeAttribute("type", s.type().xmlName());
        double[] v = s.values();
        StringBuilder b = new StringBuilder();
        for (int i = 0; i < v.length; i++) {
            b.append(i == 0 ? "" : " ").append(num(v[i]));
        }
        w.writeAttribute("value", b.toString());
        w.writeCharacters("\n");
    }

    private static void writeController(XMLStreamWriter w, ControllerBinding c)
            throws XMLStreamException {
        w.writeCharacters("  ");
        w.writeEmptyElement("controller");
        w.writeAttribute("name", c.name());
        w.writeAttribute("type", c.type().xmlName());
        w.writeAttribute("setpoint", num(c.controller().setpoint()));
        w.writeAttribute("output", num(c.controller().output()));
        w.writeAttribute("enabled", Boolean.toString(c.controller().enabled()));
        w.writeAttribute("sensor", c.source().name());
        w.writeAttribute("actuator", c.target().name());
        w.writeCharacters("\n");
    }

    /**
     * A muscle actuator (issue 19): its parameters as attributes under the world file's element
     * names and units, and both muscles' pressures now (gauge, mbar).
     */
    private static void writeMuscle(XMLStreamWriter w, org.graspsim.sim.devices.MuscleActuator m)
            throws XMLStreamException {
        w.writeCharacters("  ");
        w.writeEmptyElement("actuator");
        w.writeAttribute("name", m.name());
        w.writeAttribute("type", "muscle");
        for (var v : m.settings().fileValues()) {
            w.writeAttribute(v.name(), num(v.value()));
        }
        w.writeAttribute("flexormbar", num(m.flexorPressureMbar()));
        w.writeAttribute("extensormbar", num(m.extensorPressureMbar()));
        w.writeCharacters("\n");
    }

    private static void vec(XMLStreamWriter w, String prefix, Vec3 v) throws XMLStreamException {
        w.writeAttribute(prefix + "x", num(v.x()));
        w.writeAttribute(prefix + "y", num(v.y()));
        w.writeAttribute(prefix + "z", num(v.z()));
    }

    static String num(double d) {
        return d == 0 ? "0.0" : Double.toString(d).toLowerCase(Locale.ROOT);
    }
}
