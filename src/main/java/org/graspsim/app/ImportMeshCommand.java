package org.graspsim.app;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.graspsim.mesh.MeshImport;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code graspsim import-mesh}: a prototype file for any readable mesh (or a folder of them). */
@Command(name = "import-mesh", mixinStandardHelpOptions = true,
        description = {"Writes a prototype file for a mesh (OBJ, Open Inventor .iv, OFF as in the"
                + " Princeton Shape Benchmark): scaled to --size (longest bounding-box edge) or by"
                + " --scale, its centre of mass at the prototype origin, its collision shape"
                + " chosen by a convexity test and recorded.",
            "Given a folder, imports every mesh in it into --out DIR with a library.xml."})
final class ImportMeshCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE|DIR", description = "a mesh file or a folder")
    private Path input;

    @Option(names = "--mass", required = true, paramLabel = "G", description = "mass, g")
    private double mass;

    @ArgGroup(exclusive = true)
    private Size size;

    static final class Size {
        @Option(names = "--size", paramLabel = "CM",
                description = "longest bounding-box edge after import, cm")
        double size = Double.NaN;

        @Option(names = "--scale", paramLabel = "S",
                description = "scale factor for the file's coordinates (default 1)")
        double scale = 1;
    }

    @Option(names = "--name", paramLabel = "NAME",
            description = "prototype name (default: the file's base name)")
    private String name;

    @Option(names = "--out", required = true, paramLabel = "PROTOTYPE.xml|DIR",
            description = "the prototype file to write (a folder when importing a folder)")
    private Path out;

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() {
        if (!(mass > 0) || Double.isInfinite(mass)) {
            throw new ParameterException(spec.commandLine(), "--mass must be > 0 g, was " + mass);
        }
        MeshImport.Scaling scaling = size == null ? new MeshImport.Scaling(Double.NaN, 1)
                : new MeshImport.Scaling(size.size, size.scale);
        if (!Double.isNaN(scaling.size()) && !(scaling.size() > 0)) {
            throw new ParameterException(spec.commandLine(), "--size must be > 0 cm");
        }
        if (Double.isNaN(scaling.size()) && !(scaling.scale() > 0)) {
            throw new ParameterException(spec.commandLine(), "--scale must be > 0");
        }
        if (!Files.exists(input)) {
            throw new org.graspsim.core.InputException(input + ": no such file or folder");
        }
        PrintWriter o = spec.commandLine().getOut();
        List<MeshImport.Result> results = Files.isDirectory(input)
                ? MeshImport.importFolder(input, mass, scaling, out)
                : List.of(MeshImport.importFile(input, mass, scaling, name, out));
        for (MeshImport.Result r : results) {
            o.printf(Locale.ROOT, "%s -> %s: prototype '%s', %d triangles, scale %.6g, %s%s%n",
                    r.load().file(), r.prototypeFile(), r.name(), r.load().mesh().triangleCount(),
                    r.scale(), r.collision(), r.mass().method()
                            == org.graspsim.mesh.MassProperties.Method.SURFACE
                            ? ", open mesh (surface method)" : "");
            r.load().warnings().forEach(w -> o.println("  warning: " + w));
        }
        if (Files.isDirectory(input)) {
            o.println("library: " + out.resolve("library.xml"));
        }
        return Main.OK;
    }
}
