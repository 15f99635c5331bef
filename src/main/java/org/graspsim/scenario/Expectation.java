package org.graspsim.scenario;

import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.graspsim.core.SourceLocation;

/**
 * A criterion of a {@link Scenario}, measured on the bodies of the simulated world. Each run gets a
 * fresh {@link Evaluation}, which sees every step and gives the result at the end.
 */
public sealed interface Expectation
        permits Lifted, Held, Turned, Squared, RestsOn, PassedThrough, ForceClosure, Epsilon {
    /**
     * Where it is written.
     *
     * @return the element's location
     */
    SourceLocation where();

    /**
     * The bodies it reads, so that a scenario naming a missing body fails before it runs.
     *
     * @return body names
     */
    List<String> bodies();

    /**
     * The mark it compares against, if any.
     *
     * @return the mark's name
     */
    Optional<String> mark();

    /**
     * What is measured, for reports.
     *
     * @return e.g. "lifted cube"
     */
    String parameter();

    /**
     * The criterion in words.
     *
     * @return e.g. "&gt;= 5 cm since start"
     */
    String criterion();

    /**
     * Starts one run.
     *
     * @return a fresh evaluation
     */
    Evaluation begin();

    /** One run's evaluation of an {@link Expectation}. */
    interface Evaluation {
        /**
         * Sees the world after a step.
         *
         * @param probe the bodies
         */
        default void afterStep(BodyProbe probe) {}

        /**
         * Sees the world after a step, knowing which marks were reached.
         *
         * @param probe the bodies
         * @param marks the marks taken so far
         */
        default void afterStep(BodyProbe probe, Marks marks) {
            afterStep(probe);
        }

        /**
         * The result at the end of the run.
         *
         * @param probe the bodies
         * @param marks the poses at the marks
         * @param robotBodies the names of the robots' bodies (hand and arm links)
         * @return the result
         */
        CheckResult finish(BodyProbe probe, Marks marks, Set<String> robotBodies);
    }
}
