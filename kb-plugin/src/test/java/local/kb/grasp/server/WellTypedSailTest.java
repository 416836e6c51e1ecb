package local.kb.grasp.server;

import org.eclipse.rdf4j.model.IRI;
import org.eclipse.rdf4j.model.base.CoreDatatype;
import org.eclipse.rdf4j.model.datatypes.XMLDatatypeUtil;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.eclipse.rdf4j.model.vocabulary.XSD;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The fast datatype check decides exactly as RDF4J's XMLDatatypeUtil, the reference, on every form tried. */
class WellTypedSailTest {
    private static final List<IRI> DATATYPES = List.of(XSD.DOUBLE, XSD.FLOAT, XSD.DECIMAL, XSD.INTEGER, XSD.BOOLEAN,
            XSD.INT, XSD.LONG, XSD.NON_NEGATIVE_INTEGER, XSD.DATE, XSD.STRING);

    @Test
    void agreesWithXmlDatatypeUtil() {
        List<String> forms = new ArrayList<>(List.of("1", "+1", "-1", "007", "1.5", "+1.5E+3", "1e5", "1.", ".5", " 1",
                "1 ", "", "-", "+", "INF", "-INF", "+INF", "NaN", "1.0E-2", "1E", "e1", "1e+", "0x10", "1_000", "true",
                "false", "0", "TRUE", " true", "2147483648", "-9223372036854775809", "2024-01-31", "abc", "1.5.5", "--1"));
        Random random = new Random(12);
        String alphabet = "0123456789+-.eE ";
        for (int i = 0; i < 20_000; i++) {
            StringBuilder sb = new StringBuilder();
            for (int k = random.nextInt(7); k >= 0; k--) sb.append(alphabet.charAt(random.nextInt(alphabet.length())));
            forms.add(sb.toString());
        }
        // numbers near the ranges' ends: long mantissas and exponents
        for (int i = 0; i < 20_000; i++) {
            StringBuilder sb = new StringBuilder(random.nextBoolean() ? "-" : "");
            for (int k = random.nextInt(22); k >= 0; k--) sb.append((char) ('0' + random.nextInt(10)));
            if (random.nextBoolean()) sb.append('.').append(random.nextInt(1000));
            if (random.nextBoolean()) sb.append(random.nextBoolean() ? 'E' : 'e').append(random.nextBoolean() ? "-" : "").append(random.nextInt(2000));
            forms.add(sb.toString());
        }
        for (IRI datatype : DATATYPES) {
            for (String form : forms) {
                assertEquals(XMLDatatypeUtil.isValidValue(form, datatype),
                        WellTypedSail.isWellTyped(form, CoreDatatype.from(datatype), datatype),
                        "'" + form + "'^^" + datatype.getLocalName());
            }
        }
    }

    @Test
    void otherDatatypesAreAccepted() {
        IRI mine = SimpleValueFactory.getInstance().createIRI("urn:my-datatype");
        assertTrue(WellTypedSail.isWellTyped("anything", CoreDatatype.from(mine), mine));
        assertFalse(WellTypedSail.isWellTyped("abc", CoreDatatype.XSD.DOUBLE, XSD.DOUBLE));
    }
}
