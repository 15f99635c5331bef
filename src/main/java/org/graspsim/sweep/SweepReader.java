package org.graspsim.sweep;

import java.io.IOException;
import java.io.InputStream;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalDouble;
import java.util.OptionalInt;
import javax.xml.XMLConstants;
import javax.xml.stream.Location;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import javax.xml.transform.stax.StAXSource;
import javax.xml.transform.stream.StreamSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import javax.xml.validation.Validator;
import org.graspsim.core.InputFileException;
import org.graspsim.core.Problem;
import org.graspsim.core.SafeXml;
import org.graspsim.core.SourceLocation;
import org.graspsim.experiment.SettingsTrials;
import org.graspsim.world.PhysicsEngine;
import org.xml.sax.ErrorHandler;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;

/**
 * Reads a sweep file ({@code docs/sweep-format.md}): StAX with DTDs and external entities off
 * ({@link SafeXml}), validated against {@code sweep.xsd}, then checked: files exist, parameter
 * paths are valid, every {@code ${NAME}} is defined by every target, bounds hold. Every problem is
 * reported at once with its line and column.
 */
public final class SweepReader {
    private final Path file;
    private final List<Problem> problems = new ArrayList<>();

    private SweepReader(Path file) {
        this.file = file;
    }

    /**
     * Reads a sweep file.
     *
     * @param file the file
     * @return the sweep
     * @throws InputFileException listing every problem
     */
    public static SweepFile read(Path file) {
        return new SweepReader(file).read();
    }

    private SweepFile read() {
        if (!Files.isRegularFile(file)) {
            throw new InputFileException(
                    SourceLocation.of(file),
                    "no such sweep file" + (Files.isDirectory(file) ? " (it is a directory)" : ""));
        }
        Node root = tree();
        validate();
        valueProblems(root);
        if (!problems.isEmpty()) {
            throw new InputFileException(problems);
        }
        return sweep(root);
    }

    private SweepFile sweep(Node root) {
        String name =
                root.attr("name")
                        .orElseGet(
                                () -> {
                                    String n = file.getFileName().toString();
                                    return n.endsWith(".xml") ? n.substring(0, n.length() - 4) : n;
                                });
        String description = "";
        List<SweepFile.TargetSpec> targets = new ArrayList<>();
        List<SweepFile.ParameterSpec> parameters = new ArrayList<>();
        SweepFile.Design design = new SweepFile.Design(SweepFile.Design.Type.GRID, 0, 1, 1);
        Node designNode = null;
        Node engineNode = null;
        List<PhysicsEngine> engines = new ArrayList<>();
        Path dir = file.toAbsolutePath().getParent();
        for (Node c : root.children) {
            switch (c.name) {
                case "description" ->
                        description = c.text.toString().strip().replaceAll("\\s+", " ");
                case "scenario" -> {
                    Path f = dir.resolve(c.attr("file").orElseThrow()).normalize();
                    if (!Files.isRegularFile(f)) {
                        problem(
                                c,
                                "<scenario file=\""
                                        + c.attr("file").get()
                                        + "\">: no such"
                                        + " file "
                                        + f);
                    }
                    targets.add(
                            new SweepFile.TargetSpec(
                                    SweepFile.Kind.SCENARIO, f, "", vars(c), c.where));
                }
                case "experiment" -> {
                    Path worlds = dir.resolve(c.attr("worlds").orElse("../worlds")).normalize();
                    if (!Files.isDirectory(worlds)) {
                        problem(
                                c,
                                "<experiment worlds=\""
                                        + c.attr("worlds").orElse("../worlds")
                                        + "\">: no such directory "
                                        + worlds);
                    }
                    targets.add(
                            new SweepFile.TargetSpec(
                                    SweepFile.Kind.EXPERIMENT,
                                    worlds,
                                    c.attr("name").orElseThrow(),
                                    vars(c),
                                    c.where));
                }
                case "design" -> {
                    designNode = c;
                    design = design(c);
                }
                case "parameter" -> {
                    if (c.attr("path").orElseThrow().equals(SweepFile.ENGINE)) {
                        if (engineNode != null) {
                            problem(
                                    c,
                                    "<parameter path=\"engine\"> is varied twice (also at line "
                                            + engineNode.where.line()
                                            + ")");
                        }
                        engineNode = c;
                        engines.addAll(engines(c));
                    } else {
                        parameter(c).ifPresent(parameters::add);
                    }
                }
                default -> problem(c, "unknown element <" + c.name + ">");
            }
        }
        check(targets, parameters, design, designNode, root);
        if (!problems.isEmpty()) {
            throw new InputFileException(problems);
        }
        return new SweepFile(file, name, description, targets, parameters, design, engines);
    }

    /**
     * The engines of {@code <parameter path="engine"><values>jbullet bullet3</values>}: a
     * categorical parameter, crossed with every variant of the design.
     */
    private List<PhysicsEngine> engines(Node c) {
        Node v = c.children.get(0);
        String at = "<parameter path=\"engine\">";
        for (String a : List.of("op", "base")) {
            if (c.attr(a).isPresent()) {
                problem(
                        c,
                        at
                                + ": "
                                + a
                                + "=\""
                                + c.attr(a).get()
                                + "\" does not apply to the engine (every"
                                + " variant of the design runs on each engine listed)");
            }
        }
        if (!v.name.equals("values")) {
            problem(
                    v,
                    at
                            + ": the engine takes <values> with engine names (valid: "
                            + PhysicsEngine.names()
                            + "), not <"
                            + v.name
                            + ">");
            return List.of();
        }
        List<PhysicsEngine> out = new ArrayList<>();
        for (String name : v.text.toString().strip().split("\\s+")) {
            PhysicsEngine.byName(name).filter(e -> !out.contains(e)).ifPresent(out::add);
        }
        return out;
    }

    /**
     * The {@code <values>} the schema lets through but that are not values: in {@code <parameter
     * path="engine">} anything but an engine's name (or one listed twice), elsewhere anything but a
     * number. Checked even when the schema found other problems, so that every one is reported.
     */
    private void valueProblems(Node root) {
        for (Node c : root.children) {
            if (!c.name.equals("parameter")
                    || c.children.isEmpty()
                    || !c.children.get(0).name.equals("values")) {
                continue;
            }
            Node v = c.children.get(0);
            String path = c.attr("path").orElse("");
            List<PhysicsEngine> seen = new ArrayList<>();
            for (String t : v.text.toString().strip().split("\\s+")) {
                if (t.isEmpty()) {
                    continue;
                }
                String at = "<parameter path=\"" + path + "\">: ";
                if (path.equals(SweepFile.ENGINE)) {
                    Optional<PhysicsEngine> e = PhysicsEngine.byName(t);
                    if (e.isEmpty()) {
                        problem(
                                v,
                                at
                                        + "'"
                                        + t
                                        + "' is not an engine; valid: "
                                        + PhysicsEngine.names());
                    } else if (seen.contains(e.get())) {
                        problem(v, at + e.get() + " is listed twice");
                    } else {
                        seen.add(e.get());
                    }
                } else {
                    try {
                        xsdDouble(t);
                    } catch (NumberFormatException e) {
                        problem(
                                v,
                                at
                                        + "'"
                                        + t
                                        + "' is not a number (engine names are for"
                                        + " <parameter path=\"engine\">)");
                    }
                }
            }
        }
    }

    private Map<String, String> vars(Node c) {
        Map<String, String> vars = new LinkedHashMap<>();
        for (Node v : c.children) {
            String n = v.attr("name").orElseThrow();
            if (vars.put(n, v.attr("value").orElseThrow()) != null) {
                problem(v, "<var name=\"" + n + "\"> is defined twice");
            }
        }
        return vars;
    }

    private SweepFile.Design design(Node c) {
        SweepFile.Design.Type type =
                switch (c.attr("type").orElse("grid")) {
                    case "random" -> SweepFile.Design.Type.RANDOM;
                    case "oneAtATime" -> SweepFile.Design.Type.ONE_AT_A_TIME;
                    default -> SweepFile.Design.Type.GRID;
                };
        int samples = c.attr("samples").map(Integer::parseInt).orElse(0);
        if (type == SweepFile.Design.Type.RANDOM && samples == 0) {
            problem(c, "<design type=\"random\"> needs samples=\"N\" (variants per target)");
        }
        if (type != SweepFile.Design.Type.RANDOM && samples != 0) {
            problem(c, "<design samples=\"" + samples + "\">: samples is for type=\"random\"");
        }
        long seed = c.attr("seed").map(Long::parseLong).orElse(1L);
        int reps = c.attr("repetitions").map(Integer::parseInt).orElse(1);
        return new SweepFile.Design(type, samples, seed, reps);
    }

    private Optional<SweepFile.ParameterSpec> parameter(Node c) {
        String path = c.attr("path").orElseThrow();
        Change.Op op =
                switch (c.attr("op").orElse("set")) {
                    case "add" -> Change.Op.ADD;
                    case "scale" -> Change.Op.SCALE;
                    default -> Change.Op.SET;
                };
        String problem = Change.pathProblem(path.replaceAll("\\$\\{[A-Za-z0-9_]+}", "x"));
        if (problem != null) {
            problem(c, "<parameter path=\"" + path + "\">: " + problem);
            return Optional.empty();
        }
        if (path.contains(".rotation.") && op != Change.Op.ADD) {
            problem(
                    c,
                    "<parameter path=\""
                            + path
                            + "\">: a rotation is changed by an extra"
                            + " rotation: write op=\"add\" (degrees)");
        }
        Node v = c.children.get(0);
        OptionalInt count =
                v.attr("count")
                        .map(n -> OptionalInt.of(Integer.parseInt(n)))
                        .orElse(OptionalInt.empty());
        SweepFile.Values values =
                switch (v.name) {
                    case "values" -> {
                        List<Double> list = new ArrayList<>();
                        for (String t : v.text.toString().strip().split("\\s+")) {
                            try {
                                list.add(xsdDouble(t));
                            } catch (NumberFormatException e) {
                                // reported by valueProblems
                            }
                        }
                        yield new SweepFile.Listed(list);
                    }
                    case "range" -> {
                        double from = v.number("from");
                        double to = v.number("to");
                        int steps = Integer.parseInt(v.attr("steps").orElseThrow());
                        List<Double> list = new ArrayList<>();
                        for (int i = 0; i < steps; i++) {
                            list.add(steps == 1 ? from : from + (to - from) * i / (steps - 1));
                        }
                        yield new SweepFile.Listed(list);
                    }
                    case "uniform" -> {
                        double min = v.number("min");
                        double max = v.number("max");
                        if (!(max >= min)) {
                            problem(
                                    v,
                                    "<uniform min=\""
                                            + min
                                            + "\" max=\""
                                            + max
                                            + "\">: max must be"
                                            + " >= min");
                        }
                        yield new SweepFile.Uniform(min, max, count);
                    }
                    default -> {
                        double sd = v.number("sd");
                        if (!(sd >= 0)) {
                            problem(v, "<normal sd=\"" + sd + "\">: sd must be >= 0");
                        }
                        yield new SweepFile.Normal(v.number("mean"), sd, count);
                    }
                };
        for (double d : values instanceof SweepFile.Listed l ? l.values() : List.<Double>of()) {
            if (!Double.isFinite(d)) {
                problem(v, "<" + v.name + ">: every value must be finite, found " + d);
            }
        }
        OptionalDouble base =
                c.attr("base")
                        .map(b -> OptionalDouble.of(Double.parseDouble(b)))
                        .orElse(OptionalDouble.empty());
        return Optional.of(new SweepFile.ParameterSpec(path, op, values, base, c.where));
    }

    private void check(
            List<SweepFile.TargetSpec> targets,
            List<SweepFile.ParameterSpec> parameters,
            SweepFile.Design design,
            Node designNode,
            Node root) {
        Map<String, SweepFile.ParameterSpec> columns = new LinkedHashMap<>();
        for (SweepFile.ParameterSpec p : parameters) {
            SweepFile.ParameterSpec twin = columns.put(p.column(), p);
            if (twin != null) {
                problems.add(
                        new Problem(
                                p.where(),
                                "<parameter path=\""
                                        + p.path()
                                        + "\">"
                                        + " is varied twice (also at line "
                                        + twin.where().line()
                                        + ")"));
            }
            java.util.regex.Matcher m =
                    java.util.regex.Pattern.compile("\\$\\{([^}]*)}").matcher(p.path());
            while (m.find()) {
                for (SweepFile.TargetSpec t : targets) {
                    if (!t.vars().containsKey(m.group(1))) {
                        problems.add(
                                new Problem(
                                        p.where(),
                                        "<parameter path=\""
                                                + p.path()
                                                + "\"> uses ${"
                                                + m.group(1)
                                                + "}, which the <"
                                                + t.kind().name().toLowerCase(java.util.Locale.ROOT)
                                                + "> at line "
                                                + t.where().line()
                                                + " does not define: add <var name=\""
                                                + m.group(1)
                                                + "\" value=\"...\"/>"));
                    }
                }
            }
            if (design.type() != SweepFile.Design.Type.RANDOM && p.values().count() == 0) {
                problems.add(
                        new Problem(
                                p.where(),
                                "<parameter path=\""
                                        + p.path()
                                        + "\">: a"
                                        + " distribution in a "
                                        + (design.type() == SweepFile.Design.Type.GRID
                                                ? "grid"
                                                : "oneAtATime")
                                        + " design needs count=\"N\" (how many"
                                        + " values to draw); or use <design type=\"random\" samples=\"N\"/>"));
            }
            if (design.type() == SweepFile.Design.Type.ONE_AT_A_TIME && p.base().isEmpty()) {
                problems.add(
                        new Problem(
                                p.where(),
                                "<parameter path=\""
                                        + p.path()
                                        + "\">: a"
                                        + " oneAtATime design needs base=\"V\", the value it has while the"
                                        + " others vary"));
            }
            boolean settingsOnly =
                    List.of("timestep", "stepsPerSecond", "iterations").contains(p.path());
            for (SweepFile.TargetSpec t : targets) {
                if (t.kind() == SweepFile.Kind.EXPERIMENT && !settingsOnly) {
                    problems.add(
                            new Problem(
                                    p.where(),
                                    "<parameter path=\""
                                            + p.path()
                                            + "\">:"
                                            + " the experiment "
                                            + t.experiment()
                                            + " (line "
                                            + t.where().line()
                                            + ") varies only timestep, stepsPerSecond and iterations; run a"
                                            + " <scenario> to change the world"));
                }
            }
        }
        if (targets.isEmpty()) {
            problems.add(
                    new Problem(
                            root.where,
                            "<sweep> runs nothing: add <scenario file=...>"
                                    + " or <experiment name=...>"));
        }
        for (SweepFile.TargetSpec t : targets) {
            if (t.kind() == SweepFile.Kind.EXPERIMENT) {
                SettingsTrials.columns(t.experiment());
            }
        }
        if (designNode != null && design.repetitions() < 1) {
            problems.add(new Problem(designNode.where, "repetitions must be >= 1"));
        }
    }

    private void problem(Node n, String message) {
        problems.add(new Problem(n.where, message));
    }

    // ---- XML ----

    private Node tree() {
        XMLInputFactory f = SafeXml.inputFactory();
        f.setProperty(XMLInputFactory.IS_REPLACING_ENTITY_REFERENCES, false);
        try (java.io.Reader in = SafeXml.utf8(file, "sweep file")) {
            XMLStreamReader r = f.createXMLStreamReader(in);
            try {
                Deque<Node> open = new ArrayDeque<>();
                Node root = null;
                while (r.hasNext()) {
                    switch (r.next()) {
                        case XMLStreamConstants.DTD ->
                                throw new XMLStreamException(
                                        "a DOCTYPE is not allowed in a sweep file",
                                        r.getLocation());
                        case XMLStreamConstants.ENTITY_REFERENCE ->
                                throw new XMLStreamException(
                                        "entity '"
                                                + r.getLocalName()
                                                + "' is not defined (only the"
                                                + " five predefined entities are allowed)",
                                        r.getLocation());
                        case XMLStreamConstants.START_ELEMENT -> {
                            Node n = new Node(r.getLocalName(), where(r.getLocation()));
                            for (int i = 0; i < r.getAttributeCount(); i++) {
                                n.attributes.put(
                                        r.getAttributeLocalName(i), r.getAttributeValue(i));
                            }
                            if (!open.isEmpty()) {
                                open.peek().children.add(n);
                            }
                            open.push(n);
                        }
                        case XMLStreamConstants.CHARACTERS, XMLStreamConstants.CDATA -> {
                            if (!open.isEmpty()) {
                                open.peek().text.append(r.getText());
                            }
                        }
                        case XMLStreamConstants.END_ELEMENT -> {
                            Node done = open.pop();
                            if (open.isEmpty()) {
                                root = done;
                            }
                        }
                        default -> {}
                    }
                }
                if (root == null) {
                    throw new XMLStreamException("the file has no root element");
                }
                if (!root.name.equals("sweep")) {
                    throw new InputFileException(
                            root.where,
                            "the root element is <"
                                    + root.name
                                    + ">; a sweep file's root is <sweep>");
                }
                return root;
            } finally {
                r.close();
            }
        } catch (IOException e) {
            throw new InputFileException(
                    SourceLocation.of(file), "cannot read the file: " + e.getMessage());
        } catch (XMLStreamException e) {
            throw new InputFileException(
                    where(e.getLocation()), "not well-formed XML: " + cleaned(e.getMessage()));
        }
    }

    private void validate() {
        try (java.io.Reader in = SafeXml.utf8(file, "sweep file")) {
            XMLStreamReader r = SafeXml.inputFactory().createXMLStreamReader(in);
            Validator v = SchemaHolder.SCHEMA.newValidator();
            v.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
            v.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
            v.setErrorHandler(
                    new ErrorHandler() {
                        @Override
                        public void warning(SAXParseException e) {}

                        @Override
                        public void error(SAXParseException e) {
                            problems.add(
                                    new Problem(
                                            new SourceLocation(
                                                    file,
                                                    Math.max(0, e.getLineNumber()),
                                                    Math.max(0, e.getColumnNumber())),
                                            cleaned(e.getMessage())));
                        }

                        @Override
                        public void fatalError(SAXParseException e) {
                            error(e);
                        }
                    });
            v.validate(new StAXSource(r));
        } catch (IOException | XMLStreamException e) {
            throw new InputFileException(
                    SourceLocation.of(file), "cannot read the file: " + e.getMessage());
        } catch (SAXException e) {
            if (problems.isEmpty()) {
                problems.add(new Problem(SourceLocation.of(file), cleaned(e.getMessage())));
            }
        }
    }

    /** An xs:double as Java reads it ("INF" and "-INF" included). */
    private static double xsdDouble(String s) {
        return switch (s.strip()) {
            case "INF" -> Double.POSITIVE_INFINITY;
            case "-INF" -> Double.NEGATIVE_INFINITY;
            default -> Double.parseDouble(s.strip());
        };
    }

    private SourceLocation where(Location l) {
        return l == null
                ? SourceLocation.of(file)
                : new SourceLocation(
                        file, Math.max(0, l.getLineNumber()), Math.max(0, l.getColumnNumber()));
    }

    private static String cleaned(String message) {
        String m = message == null ? "" : message;
        int i = m.indexOf("Message: ");
        m = i >= 0 ? m.substring(i + "Message: ".length()) : m;
        return m.replaceFirst("^cvc-[a-zA-Z0-9.-]+: ", "");
    }

    /** One element with its location. */
    private static final class Node {
        final String name;
        final SourceLocation where;
        final Map<String, String> attributes = new LinkedHashMap<>();
        final StringBuilder text = new StringBuilder();
        final List<Node> children = new ArrayList<>();

        Node(String name, SourceLocation where) {
            this.name = name;
            this.where = where;
        }

        Optional<String> attr(String a) {
            return Optional.ofNullable(attributes.get(a));
        }

        double number(String a) {
            return xsdDouble(attributes.get(a));
        }
    }

    private static final class SchemaHolder {
        static final Schema SCHEMA = load();

        private static Schema load() {
            URL url = SweepReader.class.getResource("/org/graspsim/sweep/sweep.xsd");
            if (url == null) {
                throw new IllegalStateException("sweep.xsd is missing from the class path");
            }
            try (InputStream in = url.openStream()) {
                SchemaFactory f = SchemaFactory.newDefaultInstance();
                f.setProperty(XMLConstants.ACCESS_EXTERNAL_DTD, "");
                f.setProperty(XMLConstants.ACCESS_EXTERNAL_SCHEMA, "");
                return f.newSchema(new StreamSource(in, url.toString()));
            } catch (IOException | SAXException e) {
                throw new IllegalStateException("cannot load sweep.xsd", e);
            }
        }
    }
}
