package org.graspsim.app;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;

/** {@code check} lists every muscle actuator's parameters, defaults included (issue 19). */
class CheckMuscleListingTest {
    @Test
    void checkListsTheMuscleParametersInTheFilesUnits() {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code =
                Main.execute(
                        new String[] {"check", "worlds/muscle-finger.xml"},
                        new PrintWriter(out),
                        new PrintWriter(err));
        assertEquals(0, code, err.toString());
        String o = out.toString();
        assertTrue(o.contains(": muscles radius "), o);
        for (String part :
                new String[] {
                    " mm length ",
                    " braidangle ",
                    " deg ",
                    " supply ",
                    " bar ",
                    " valvegain ",
                    " per bar ",
                    " damping ",
                    " N·m·s/rad friction ",
                    " N·m"
                }) {
            assertTrue(o.contains(part), part + " in " + o);
        }
    }
}
