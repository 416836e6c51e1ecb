package local.kb.grasp.functions;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** kbf:outwardNormalCell, kbf:partnerNormalCell and kbf:antiparallelGap through SPARQL on a real RDF4J store. */
class PairSearchFunctionsTest {
    static Store store;

    @BeforeAll
    static void load() throws Exception {
        store = new Store(FaceFunctionsTestPart.turtle());
    }

    @AfterAll
    static void close() {
        store.close();
    }

    static Double gap(String a, String b) {
        var v = store.value("SELECT (kbf:antiparallelGap(ex:" + a + ", ex:" + b + ", 1.0) AS ?v) {}");
        return v == null ? null : Double.valueOf(v.stringValue());
    }

    static String cell(String f) {
        var v = store.value("SELECT (kbf:outwardNormalCell(ex:" + f + ", 1.0) AS ?v) {}");
        return v == null ? null : v.stringValue();
    }

    static Set<String> partnerCells(String f) {
        Set<String> cells = new HashSet<>();
        for (var row : store.select("SELECT ?c { VALUES ?k { 0 1 2 3 4 5 6 7 } BIND(kbf:partnerNormalCell(ex:" + f + ", 1.0, ?k) AS ?c) }")) {
            cells.add(row.getValue("c").stringValue());
        }
        return cells;
    }

    @Test
    void gapsOfTheFixtureFaces() {
        // square: z = 0, outward +z; halfAbove: z = 50, outward -z; disc: z = -50, outward -z;
        // reversed: the square's plane, outward -z
        for (String m : new String[] {"", "_m"}) {
            assertEquals(50, gap("square" + m, "halfAbove" + m), 1e-8, "facing each other" + m);
            assertEquals(50, gap("halfAbove" + m, "square" + m), 1e-8);
            assertEquals(-50, gap("square" + m, "disc" + m), 1e-8, "back to back" + m);
            assertEquals(0, gap("square" + m, "reversed" + m), 1e-8, "one plane" + m);
            assertNull(gap("square" + m, "disjoint" + m), "parallel, not antiparallel");
        }
        assertNull(gap("square", "shaft"), "a cylinder");
        assertNull(gap("square", "nothing"));
    }

    @Test
    void partnersMeetInACell() {
        assertTrue(partnerCells("square").contains(cell("halfAbove")));
        assertTrue(partnerCells("square_m").contains(cell("disc_m")));
        assertTrue(partnerCells("square").contains(cell("reversed")), "outward -z, whatever the rounding noise of its axes");
        assertNotEquals(cell("square"), cell("reversed"));
        assertTrue(partnerCells("square").size() <= 8);
    }

    @Test
    void badArgumentsLeaveTheVariableUnbound() {
        assertNull(cell("shaft"));
        assertNull(store.value("SELECT (kbf:outwardNormalCell(ex:square) AS ?v) {}"));
        assertNull(store.value("SELECT (kbf:outwardNormalCell(ex:square, \"1\") AS ?v) {}"));
        assertNull(store.value("SELECT (kbf:partnerNormalCell(ex:square, 1.0, 8) AS ?v) {}"));
        assertNull(store.value("SELECT (kbf:partnerNormalCell(ex:square, 1.0, 0.5) AS ?v) {}"));
        assertNull(store.value("SELECT (kbf:antiparallelGap(ex:square, ex:halfAbove, 0) AS ?v) {}"));
    }
}
