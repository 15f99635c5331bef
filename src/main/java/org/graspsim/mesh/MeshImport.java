package org.graspsim.mesh;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.graspsim.core.InputException;
import org.graspsim.core.math.Vec3;

/**
 * Turns mesh files (Princeton Shape Benchmark OFF files, OBJ, Open Inventor) into prototype
 * files (thesis 4.1.4, 6.1.3): scaled to a requested size or by a factor, the centre of mass at
 * the prototype origin, the collision choice recorded, so that an object drops into any world
 * with one {@code <prototype file="..."/>}.
 */
public final class MeshImport {
    private MeshImport() {}

    /**
     * How to scale an imported mesh.
     *
     * @param size the wanted longest edge of the bounding box, cm (NaN: use {@code scale})
     * @param scale a factor applied to the file's coordinates (used when size is NaN)
     */
    public record Scaling(double size, double scale) {}

    /**
     * What one import produced.
     *
     * @param prototypeFile the file written
     * @param name the prototype's name
     * @param load the mesh as read
     * @param scale the scale factor used
     * @param mass the mass properties of the scaled mesh
     * @param collision "hull" or "concave"
     */
    public record Result(Path prototypeFile, String name, MeshLoad load, double scale,
            MassProperties mass, String collision) {}

    /**
     * Imports one mesh file into a prototype file.
     *
     * @param meshFile the mesh
     * @param mass its mass, g (&gt; 0)
     * @param scaling the size or scale
     * @param name the prototype name, or null for the file's base name
     * @param out the prototype file to write
     * @return what was written
     */
    public static Result importFile(Path meshFile, double mass, Scaling scaling, String name,
            Path out) {
        MeshLoad load = MeshFiles.read(meshFile);
        Bounds b = load.mesh().bounds();
        double longest = Math.max(b.size().x(), Math.max(b.size().y(), b.size().z()));
        double scale = Double.isNaN(scaling.size()) ? scaling.scale() : scaling.size() / longest;
        if (!(scale > 0) || !Double.isFinite(scale)) {
            throw new InputException(meshFile + ": cannot scale a mesh whose bounding box is "
                    + b.size() + " to size " + scaling.size() + " cm");
        }
        TriangleMesh scaled = load.mesh().scaled(new Vec3(scale, scale, scale));
        MassProperties mp = MassProperties.of(scaled, mass);
        String collision = Convexity.of(scaled).convex() ? "hull" : "concave";
        String protoName = name != null ? name : baseName(meshFile);
        write(out, xml(meshFile, out, protoName, load, scale, mass, mp, collision));
        return new Result(out, protoName, load, scale, mp, collision);
    }

    /**
     * Imports every mesh file of a folder into prototype files in an output folder, with a
     * {@code library.xml} that includes them all.
     *
     * @param folder the meshes (files with the extensions {@link MeshFiles#EXTENSIONS})
     * @param mass the mass of each object, g
     * @param scaling the size or scale of each
     * @param outDir the folder for the prototype files (created if needed)
     * @return one result per mesh, in file name order
     */
    public static List<Result> importFolder(Path folder, double mass, Scaling scaling,
            Path outDir) {
        List<Path> meshes;
        try (Stream<Path> s = Files.list(folder)) {
            meshes = s.filter(p -> MeshFiles.EXTENSIONS.contains(extension(p))).sorted().toList();
            Files.createDirectories(outDir);
        } catch (IOException e) {
            throw new InputException(folder + ": cannot list the folder: " + e.getMessage(), e);
        }
        if (meshes.isEmpty()) {
            throw new InputException(folder + ": no mesh files (." + String.join(", .",
                    MeshFiles.EXTENSIONS) + ") in this folder");
        }
        List<Result> results = new ArrayList<>();
        StringBuilder lib = new StringBuilder("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                + "<!-- Object library imported by graspsim import-mesh from " + folder + " -->\n"
                + "<library>\n");
        for (Path m : meshes) {
            String name = baseName(m);
            Result r = importFile(m, mass, scaling, name, outDir.resolve(name + ".xml"));
            results.add(r);
            lib.append("  <prototype file=\"").append(escape(name)).append(".xml\"/>\n");
        }
        lib.append("</library>\n");
        write(outDir.resolve("library.xml"), lib.toString());
        return results;
    }

    private static String xml(Path meshFile, Path out, String name, MeshLoad load, double scale,
            double mass, MassProperties mp, String collision) {
        Path dir = out.toAbsolutePath().getParent();
        String rel = dir.relativize(meshFile.toAbsolutePath()).toString().replace('\\', '/');
        Vec3 c = mp.centreOfMass();
        Bounds b = load.mesh().scaled(new Vec3(scale, scale, scale)).bounds();
        String method = mp.method() == MassProperties.Method.SOLID
                ? String.format(Locale.ROOT, "closed mesh, volume %.4g cm³", mp.volume())
                : "open mesh: centre of mass by the surface method (thesis 6.2)";
        return String.format(Locale.ROOT, """
                <?xml version="1.0" encoding="UTF-8"?>
                <!-- Imported by graspsim import-mesh from %s: %d vertices, %d triangles;
                     %s; scaled by %s to a bounding box of %.4g x %.4g x %.4g cm.
                     The centre of mass is at the prototype origin. Collision: %s. -->
                <prototype name="%s">
                  <geometry type="mesh" collision="%s">
                    <file>%s</file>
                    <scale>%s %s %s</scale>
                    <mass>%s</mass>
                    <position>%s %s %s</position>
                  </geometry>
                </prototype>
                """, escape(meshFile.getFileName().toString()), load.mesh().vertexCount(),
                load.mesh().triangleCount(), method, num(scale), b.size().x(), b.size().y(),
                b.size().z(), collision.equals("hull") ? "convex hull (the mesh is convex)"
                        : "concave (the mesh is not convex)",
                escape(name), collision, escape(rel), num(scale), num(scale), num(scale),
                num(mass), num(-c.x()), num(-c.y()), num(-c.z()));
    }

    private static void write(Path out, String text) {
        try {
            Path parent = out.toAbsolutePath().getParent();
            Files.createDirectories(parent);
            Files.writeString(out, text);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + out + ": " + e.getMessage(), e);
        }
    }

    private static String extension(Path p) {
        String n = p.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot < 0 ? "" : n.substring(dot + 1).toLowerCase(Locale.ROOT);
    }

    private static String baseName(Path p) {
        String n = p.getFileName().toString();
        int dot = n.lastIndexOf('.');
        String base = dot < 0 ? n : n.substring(0, dot);
        String clean = base.replaceAll("[^A-Za-z0-9_.-]", "_");
        return clean.isEmpty() ? "mesh" : clean;
    }

    private static String num(double d) {
        return Double.toString(d);
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace("\"", "&quot;")
                .replace("--", "- -");
    }
}
