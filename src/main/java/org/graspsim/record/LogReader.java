package org.graspsim.record;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import javax.xml.stream.Location;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.graspsim.core.InputFileException;
import org.graspsim.core.SafeXml;
import org.graspsim.core.SourceLocation;
import org.graspsim.core.math.Quat;
import org.graspsim.core.math.Vec3;

/**
 * Reads simulation logs as a stream, in constant memory. A log that was cut off (a crash, a
 * kill, a full disk) reads back up to its last complete step, and the summary says it was
 * incomplete and where it ended. A file that is not a log, or a log whose complete parts are
 * malformed, is refused with an {@link InputFileException} naming the line; nothing else is
 * thrown. DTDs and external entities are not read.
 */
public final class LogReader {
    private LogReader() {}

    /**
     * What a log holds.
     *
     * @param file the file
     * @param world the world file it was recorded from
     * @param timestep the simulator's timestep, s
     * @param every the recording interval, steps
     * @param channels what each step holds
     * @param steps complete steps read
     * @param firstTime time of the first step, s (NaN when there is none)
     * @param lastTime time of the last complete step, s (NaN when there is none)
     * @param complete whether the log ended properly
     * @param end where and why reading stopped early, empty for a complete log
     */
    public record Summary(Path file, String world, double timestep, int every,
            LogChannels channels, long steps, double firstTime, double lastTime,
            boolean complete, String end) {}

    /**
     * A whole log in memory (for tests and short logs; stream long ones).
     *
     * @param summary the summary
     * @param steps every complete step
     */
    public record RecordedLog(Summary summary, List<LogStep> steps) {}

    /**
     * Reads a whole log into memory.
     *
     * @param file the log
     * @return its steps and summary
     * @throws InputFileException if the file is not a readable log
     */
    public static RecordedLog readAll(Path file) {
        List<LogStep> steps = new ArrayList<>();
        Summary s = read(file, steps::add);
        return new RecordedLog(s, steps);
    }

    /**
     * Streams a log's complete steps to a consumer.
     *
     * @param file the log
     * @param consumer receives each complete step, in order
     * @return the summary
     * @throws InputFileException if the file is not a readable log
     */
    public static Summary read(Path file, Consumer<LogStep> consumer) {
        try (InputStream in = new BufferedInputStream(Files.newInputStream(file), 1 << 16)) {
            return new Parser(file, in, consumer).parse();
        } catch (IOException e) {
            throw new InputFileException(SourceLocation.of(file), "cannot read the log: "
                    + e.getMessage());
        }
    }

    /** One pass over a log. */
    private static final class Parser {
        private final Path file;
        private final InputStream in;
        private final Consumer<LogStep> consumer;
        private XMLStreamReader x;
        private String world = "";
        private double timestep = Double.NaN;
        private int every = 1;
        private final List<String> bodies = new ArrayList<>();
        private final List<LogChannels.Sensor> sensors = new ArrayList<>();
        private final List<String> controllers = new ArrayList<>();
        private final List<LogChannels.Target> targets = new ArrayList<>();
        private long count;
        private double first = Double.NaN;
        private double last = Double.NaN;

        Parser(Path file, InputStream in, Consumer<LogStep> consumer) {
            this.file = file;
            this.in = in;
            this.consumer = consumer;
        }

        Summary parse() {
            XMLInputFactory f = SafeXml.inputFactory();
            f.setProperty(XMLInputFactory.IS_COALESCING, false);
            boolean started = false;
            try {
                x = f.createXMLStreamReader(in);
                while (x.hasNext()) {
                    int ev = x.next();
                    if (ev != XMLStreamConstants.START_ELEMENT) {
                        if (ev == XMLStreamConstants.END_ELEMENT && x.getLocalName().equals("log")) {
                            return summary(true, "");
                        }
                        continue;
                    }
                    String name = x.getLocalName();
                    if (!started) {
                        if (!name.equals("log")) {
                            throw error("the root element is <" + name + ">, not <log>: this is"
                                    + " not a graspsim simulation log");
                        }
                        started = true;
                        header();
                    } else if (name.equals("channels")) {
                        channels();
                    } else if (name.equals("step")) {
                        LogStep s = step();
                        if (count == 0) {
                            first = s.time();
                        }
                        last = s.time();
                        count++;
                        consumer.accept(s);
                    } else {
                        throw error("unexpected <" + name + ">; a log holds <channels> and <step>");
                    }
                }
                return summary(false, "the file ends before </log>");
            } catch (XMLStreamException e) {
                if (!started) {
                    throw new InputFileException(where(e.getLocation()),
                            "not a readable log: " + e.getMessage());
                }
                return summary(false, "cut off at " + where(e.getLocation()) + " after "
                        + count + " complete steps");
            }
        }

        private Summary summary(boolean complete, String end) {
            return new Summary(file, world, timestep, every,
                    new LogChannels(bodies, sensors, controllers, targets), count, first, last,
                    complete, end);
        }

        private void header() {
            world = attr("world");
            timestep = number(attr("timestep"));
            every = (int) number(attr("every"));
            String v = attr("version");
            if (!v.equals(Integer.toString(LogWriter.VERSION))) {
                throw error("log version " + v + "; this graspsim reads version "
                        + LogWriter.VERSION);
            }
        }

        private void channels() throws XMLStreamException {
            while (x.hasNext()) {
                int ev = x.next();
                if (ev == XMLStreamConstants.END_ELEMENT && x.getLocalName().equals("channels")) {
                    return;
                }
                if (ev != XMLStreamConstants.START_ELEMENT) {
                    continue;
                }
                switch (x.getLocalName()) {
                    case "body" -> bodies.add(attr("name"));
                    case "sensor" -> sensors.add(new LogChannels.Sensor(attr("name"),
                            attr("type"), (int) number(attr("size"))));
                    case "controller" -> controllers.add(attr("name"));
                    case "target" -> targets.add(new LogChannels.Target(attr("joint"),
                            attr("source")));
                    default -> throw error("unexpected <" + x.getLocalName() + "> in <channels>");
                }
            }
        }

        private LogStep step() throws XMLStreamException {
            long n = (long) number(attr("n"));
            double t = number(attr("t"));
            LogStep.BodyState[] b = new LogStep.BodyState[bodies.size()];
            double[][] s = new double[sensors.size()][];
            LogStep.ControllerState[] c = new LogStep.ControllerState[controllers.size()];
            List<LogStep.ContactRecord> k = new ArrayList<>();
            double[] tg = targets.isEmpty() ? new double[0] : null;
            while (x.hasNext()) {
                int ev = x.next();
                if (ev == XMLStreamConstants.END_ELEMENT && x.getLocalName().equals("step")) {
                    checkFilled(b, "body");
                    checkFilled(s, "sensor");
                    checkFilled(c, "controller");
                    if (tg == null) {
                        throw error("<step> lacks its joint targets <t>");
                    }
                    return new LogStep(n, t, List.of(b), List.of(s), List.of(c), k, tg);
                }
                if (ev != XMLStreamConstants.START_ELEMENT) {
                    continue;
                }
                switch (x.getLocalName()) {
                    case "b" -> b[index(b.length)] = new LogStep.BodyState(vec(attr("p")),
                            quat(attr("q")), vec(attr("v")), vec(attr("w")));
                    case "s" -> s[index(s.length)] = numbers(attr("v"), -1);
                    case "c" -> c[index(c.length)] = new LogStep.ControllerState(
                            number(attr("sp")), number(attr("out")),
                            Boolean.parseBoolean(attr("en")));
                    case "t" -> tg = numbers(attr("v"), targets.size());
                    case "k" -> k.add(new LogStep.ContactRecord(body(attr("a")), body(attr("b")),
                            vec(attr("p")), vec(attr("n")), number(attr("imp"))));
                    default -> throw error("unexpected <" + x.getLocalName() + "> in <step>");
                }
            }
            throw new XMLStreamException("the file ends inside a step", x.getLocation());
        }

        private void checkFilled(Object[] a, String what) {
            for (int i = 0; i < a.length; i++) {
                if (a[i] == null) {
                    throw error("<step> lacks " + what + " " + i);
                }
            }
        }

        private int index(int size) {
            int i = (int) number(attr("i"));
            if (i < 0 || i >= size) {
                throw error("index " + i + " out of range 0.." + (size - 1));
            }
            return i;
        }

        private int body(String text) {
            int i = (int) number(text);
            if (i < 0 || i >= bodies.size()) {
                throw error("body index " + i + " out of range 0.." + (bodies.size() - 1));
            }
            return i;
        }

        private String attr(String name) {
            String v = x.getAttributeValue(null, name);
            if (v == null) {
                throw error("<" + x.getLocalName() + "> lacks the attribute " + name);
            }
            return v;
        }

        private double number(String text) {
            try {
                return Double.parseDouble(text);
            } catch (NumberFormatException e) {
                throw error("'" + text + "' is not a number");
            }
        }

        private double[] numbers(String text, int expected) {
            String[] parts = text.isBlank() ? new String[0] : text.trim().split(" ");
            if (expected >= 0 && parts.length != expected) {
                throw error("expected " + expected + " numbers, found '" + text + "'");
            }
            double[] d = new double[parts.length];
            for (int i = 0; i < d.length; i++) {
                d[i] = number(parts[i]);
            }
            return d;
        }

        private Vec3 vec(String text) {
            double[] d = numbers(text, 3);
            return new Vec3(d[0], d[1], d[2]);
        }

        private Quat quat(String text) {
            double[] d = numbers(text, 4);
            return new Quat(d[0], d[1], d[2], d[3]);
        }

        private InputFileException error(String message) {
            return new InputFileException(where(x.getLocation()), message);
        }

        private SourceLocation where(Location l) {
            return l == null ? SourceLocation.of(file)
                    : new SourceLocation(file, Math.max(0, l.getLineNumber()),
                            Math.max(0, l.getColumnNumber()));
        }
    }
}
