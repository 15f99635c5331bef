package org.graspsim.scenario;

import java.util.List;
import java.util.Objects;
import org.graspsim.core.SourceLocation;

/** One phase of a {@link Scenario}. */
public sealed interface Phase permits Phase.Move, Phase.Wait, Phase.Mark {
    /**
     * Where the phase is written.
     *
     * @return its element's location
     */
    SourceLocation where();

    /**
     * How long the phase takes.
     *
     * @param quick whether the quick duration applies
     * @return s (&ge; 0)
     */
    double duration(boolean quick);

    /**
     * Targets ramp linearly from their values at the start of the phase to the given angles
     * over the duration; a duration of 0 sets them at once.
     *
     * @param targets the joints and their final targets
     * @param seconds the duration, s
     * @param quickSeconds the duration under {@code --quick}, s
     * @param where the element
     */
    record Move(List<TargetSetting> targets, double seconds, double quickSeconds,
            SourceLocation where) implements Phase {
        /** Copies the list. */
        public Move {
            targets = List.copyOf(targets);
            Objects.requireNonNull(where, "where");
        }

        @Override
        public double duration(boolean quick) {
            return quick ? quickSeconds : seconds;
        }
    }

    /**
     * Every target held for a while.
     *
     * @param seconds the duration, s
     * @param quickSeconds the duration under {@code --quick}, s
     * @param where the element
     */
    record Wait(double seconds, double quickSeconds, SourceLocation where) implements Phase {
        /** Checks the location. */
        public Wait {
            Objects.requireNonNull(where, "where");
        }

        @Override
        public double duration(boolean quick) {
            return quick ? quickSeconds : seconds;
        }
    }

    /**
     * Remembers every body's pose at this moment under a name, for the criteria.
     *
     * @param name the mark's name
     * @param where the element
     */
    record Mark(String name, SourceLocation where) implements Phase {
        /** Checks the components. */
        public Mark {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(where, "where");
        }

        @Override
        public double duration(boolean quick) {
            return 0;
        }
    }
}
