package org.graspsim.app;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.graspsim.core.InputException;
import org.graspsim.sweep.cluster.ClusterSettings;
import org.graspsim.sweep.cluster.WorkerMember;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code graspsim worker}: a Hazelcast member that runs sweep variants. */
@Command(name = "worker", mixinStandardHelpOptions = true,
        description = {"Starts a Hazelcast cluster member that runs the variants of sweeps"
                + " started with 'graspsim sweep ... --cluster/--join' (each in a simulator of"
                + " its own, --workers at once) until it is stopped (Ctrl-C).",
            "The sweep's world and model files are sent to it; with --root DIR its own copies"
                + " below DIR are compared with the sweep's, and it is refused if one differs,"
                + " as is a member with another graspsim build."})
final class WorkerCommand implements Callable<Integer> {
    @Option(names = "--cluster", paramLabel = "CONFIG.xml",
            description = "the Hazelcast XML configuration of the cluster")
    private Path cluster;

    @Option(names = "--join", paramLabel = "HOST:PORT,...",
            description = "members to join over TCP/IP (no multicast), e.g. 127.0.0.1:5701")
    private String join;

    @Option(names = "--cluster-name", paramLabel = "NAME", defaultValue = "graspsim",
            description = "with --join: the cluster's name (default: ${DEFAULT-VALUE})")
    private String clusterName;

    @Option(names = "--workers", paramLabel = "N",
            description = "variants run at once (default: the core count)")
    private Integer workers;

    @Option(names = "--root", paramLabel = "DIR",
            description = "where this member's own world and model files are (checked against"
                    + " the sweep's)")
    private Path root;

    @Option(names = "--port", paramLabel = "PORT", defaultValue = "5701",
            description = "with --join: this member's port (the next free one if taken;"
                    + " default: ${DEFAULT-VALUE})")
    private int port;

    @Spec
    private picocli.CommandLine.Model.CommandSpec spec;

    @Override
    public Integer call() throws InterruptedException {
        if (cluster != null && join != null) {
            throw new InputException("give --cluster or --join, not both");
        }
        int n = workers != null ? workers : Runtime.getRuntime().availableProcessors();
        if (n < 1) {
            throw new InputException("--workers " + n + ": expected a whole number >= 1");
        }
        if (root != null && !Files.isDirectory(root)) {
            throw new InputException("--root " + root + ": no such directory");
        }
        WorkerMember.serve(ClusterSettings.of(cluster, join, clusterName, port), n,
                Optional.ofNullable(root), spec.commandLine().getOut());
        return Main.OK;
    }
}
