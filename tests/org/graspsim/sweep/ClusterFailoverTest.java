package org.graspsim.sweep;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.UUID;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * A sweep on a Hazelcast cluster of two worker JVMs on the loopback interface (each started by the
 * test from its class path, one worker each; the test JVM is the driver, a lite member): one worker
 * is killed (SIGKILL) while the variants run; every variant is in results.csv once, with the same
 * values as the same sweep run locally. A member whose own copy of the world differs is refused.
 */
@Tag("network")
class ClusterFailoverTest {
    @TempDir Path dir;

    private final List<Process> members = new ArrayList<>();

    @AfterEach
    void stop() {
        members.forEach(Process::destroyForcibly);
    }

    private static final String SWEEP =
            """
            <sweep name="failover">
              <scenario file="s.xml"/>
              <parameter path="instance[dropper].position.x" op="add">
                <values>0 1 2 4 5 6</values></parameter>
              <parameter path="phase[3].duration"><values>1.2</values></parameter>
            </sweep>
            """;

    private static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    /** Starts {@code graspsim worker} in a JVM of its own; returns its "UP" line. */
    private String worker(String cluster, String join, int port, String... extra) throws Exception {
        List<String> cmd =
                new ArrayList<>(
                        List.of(
                                Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                                "-Xmx256m",
                                "-cp",
                                System.getProperty("java.class.path"),
                                "org.graspsim.app.Main",
                                "worker",
                                "--join",
                                join,
                                "--cluster-name",
                                cluster,
                                "--port",
                                Integer.toString(port),
                                "--workers",
                                "1"));
        cmd.addAll(List.of(extra));
        Process p =
                new ProcessBuilder(cmd)
                        .redirectErrorStream(true)
                        .redirectInput(ProcessBuilder.Redirect.PIPE)
                        .start();
        members.add(p);
        LinkedBlockingQueue<String> up = new LinkedBlockingQueue<>();
        Thread reader =
                new Thread(
                        () -> {
                            try (BufferedReader r =
                                    new BufferedReader(
                                            new InputStreamReader(
                                                    p.getInputStream(), StandardCharsets.UTF_8))) {
                                for (String line; (line = r.readLine()) != null; ) {
                                    if (line.startsWith("graspsim worker UP")) {
                                        up.add(line);
                                    }
                                }
                            } catch (IOException e) {
                                // the member was killed
                            }
                        });
        reader.setDaemon(true);
        reader.start();
        String line = up.poll(90, TimeUnit.SECONDS);
        assertTrue(line != null, "worker did not come up: " + cmd);
        return line;
    }

    @Test
    @Timeout(value = 300, unit = TimeUnit.SECONDS)
    void aKilledMemberLosesNoVariant() throws Exception {
        SweepFixture.write(dir);
        Path sweep = Files.writeString(dir.resolve("failover.xml"), SWEEP);
        String cluster = "graspsim-test-" + UUID.randomUUID();
        int[] ports = {freePort(), freePort(), freePort()};
        String join = "127.0.0.1:" + ports[0] + ",127.0.0.1:" + ports[1] + ",127.0.0.1:" + ports[2];
        String first = worker(cluster, join, ports[0]);
        String second = worker(cluster, join, ports[1]);
        Path out = dir.resolve("cluster");
        CompletableFuture<SweepFixture.Run> driver =
                CompletableFuture.supplyAsync(
                        () ->
                                SweepFixture.main(
                                        "sweep",
                                        sweep.toString(),
                                        "--join",
                                        join,
                                        "--cluster-name",
                                        cluster,
                                        "--port",
                                        Integer.toString(ports[2]),
                                        "--out",
                                        out.toString(),
                                        "--wait",
                                        "60"));
        Path csv = out.resolve("results.csv");
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(150);
        while (!(Files.exists(csv) && Files.readAllLines(csv).size() >= 2)) {
            assertTrue(
                    System.nanoTime() < deadline && !driver.isDone(),
                    "no result arrived: " + (driver.isDone() ? driver.get().err() : ""));
            Thread.sleep(100);
        }
        int before = Files.readAllLines(csv).size() - 1;
        members.get(0).destroyForcibly().waitFor();
        SweepFixture.Run run = driver.get(200, TimeUnit.SECONDS);
        assertEquals(0, run.code(), run.err());
        assertTrue(run.err().contains("member " + address(first) + " left"), run.err());

        Map<Integer, List<String>> rows = SweepDeterminismTest.rows(csv);
        assertEquals(List.of(1, 2, 3, 4, 5, 6), List.copyOf(rows.keySet()), run.err());
        assertTrue(before < 6, "the kill came after every variant had finished");
        List<String> header = SweepDeterminismTest.header(csv);
        int worker = header.indexOf("worker");
        String survivor = address(second);
        String killed = address(first);
        assertTrue(
                rows.values().stream()
                        .allMatch(
                                r ->
                                        r.get(worker).startsWith(survivor)
                                                || r.get(worker).startsWith(killed)),
                rows.toString());
        assertTrue(
                rows.values().stream().filter(r -> r.get(worker).startsWith(survivor)).count()
                        >= 6 - before,
                "the survivor ran the variants left at the kill");

        // the same rows as on this machine
        SweepFixture.Run local =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--workers",
                        "2",
                        "--out",
                        dir.resolve("local").toString());
        assertEquals(0, local.code(), local.err());
        Map<Integer, List<String>> here =
                SweepDeterminismTest.rows(dir.resolve("local/results.csv"));
        int wall = header.indexOf("wall_s");
        for (int i : rows.keySet()) {
            List<String> a = new ArrayList<>(rows.get(i));
            List<String> b = new ArrayList<>(here.get(i));
            for (int c : List.of(wall, worker)) {
                a.set(c, "");
                b.set(c, "");
            }
            assertEquals(b, a, "variant " + i + " on the cluster and locally");
        }
    }

    /** A member runs each variant on the variant's engine: the rows are the local run's. */
    @Test
    @Timeout(value = 240, unit = TimeUnit.SECONDS)
    void aMemberRunsEachVariantOnItsEngine() throws Exception {
        SweepFixture.write(dir);
        Path sweep =
                Files.writeString(
                        dir.resolve("engines.xml"),
                        """
                        <sweep name="engines">
                          <scenario file="s.xml"/>
                          <parameter path="engine"><values>jbullet bullet3</values></parameter>
                          <parameter path="instance[dropper].position.x" op="add"><values>0 4</values></parameter>
                        </sweep>
                        """);
        String cluster = "graspsim-test-" + UUID.randomUUID();
        int[] ports = {freePort(), freePort()};
        String join = "127.0.0.1:" + ports[0] + ",127.0.0.1:" + ports[1];
        worker(cluster, join, ports[0]);
        Path out = dir.resolve("cluster");
        SweepFixture.Run run =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--quick",
                        "--join",
                        join,
                        "--cluster-name",
                        cluster,
                        "--port",
                        Integer.toString(ports[1]),
                        "--out",
                        out.toString(),
                        "--wait",
                        "60");
        assertEquals(0, run.code(), run.err());
        SweepFixture.Run local =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--quick",
                        "--workers",
                        "1",
                        "--out",
                        dir.resolve("local").toString());
        assertEquals(0, local.code(), local.err());
        List<String> header = SweepDeterminismTest.header(out.resolve("results.csv"));
        Map<Integer, List<String>> rows = SweepDeterminismTest.rows(out.resolve("results.csv"));
        Map<Integer, List<String>> here =
                SweepDeterminismTest.rows(dir.resolve("local/results.csv"));
        assertEquals(List.of(1, 2, 3, 4), List.copyOf(rows.keySet()));
        assertEquals("bullet3", rows.get(3).get(header.indexOf("engine")));
        for (int i : rows.keySet()) {
            List<String> a = new ArrayList<>(rows.get(i));
            List<String> b = new ArrayList<>(here.get(i));
            for (int c : List.of(header.indexOf("wall_s"), header.indexOf("worker"))) {
                a.set(c, "");
                b.set(c, "");
            }
            assertEquals(b, a, "variant " + i + " on the cluster and locally");
        }
    }

    private static String address(String upLine) {
        // "graspsim worker UP [127.0.0.1]:5701, cluster ..."
        return upLine.substring("graspsim worker UP ".length(), upLine.indexOf(','));
    }

    @Test
    @Timeout(value = 180, unit = TimeUnit.SECONDS)
    void aMemberWithOtherWorldContentIsRefused() throws Exception {
        SweepFixture.write(dir);
        Path sweep = Files.writeString(dir.resolve("failover.xml"), SWEEP);
        Path other = Files.createDirectories(dir.resolve("other"));
        SweepFixture.write(other);
        Files.writeString(
                other.resolve("w.xml"),
                Files.readString(other.resolve("w.xml"))
                        .replace("<mass>20</mass>", "<mass>21</mass>"));
        String cluster = "graspsim-test-" + UUID.randomUUID();
        int[] ports = {freePort(), freePort()};
        String join = "127.0.0.1:" + ports[0] + ",127.0.0.1:" + ports[1];
        worker(cluster, join, ports[0], "--root", other.toString());
        SweepFixture.Run run =
                SweepFixture.main(
                        "sweep",
                        sweep.toString(),
                        "--join",
                        join,
                        "--cluster-name",
                        cluster,
                        "--port",
                        Integer.toString(ports[1]),
                        "--out",
                        dir.resolve("refused").toString(),
                        "--wait",
                        "60");
        assertEquals(2, run.code(), run.err());
        assertTrue(run.err().contains("has other contents for [w.xml]"), run.err());
        assertTrue(!Files.exists(dir.resolve("refused/results.csv")));
    }
}
