package local.kb.grasp.server;

import org.eclipse.rdf4j.query.resultio.TupleQueryResultFormat;
import org.eclipse.rdf4j.rio.RDFFormat;
import org.junit.jupiter.api.Test;

import java.util.Optional;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The format chosen for an Accept header (expected values read off RFC 9110 §12.5.1 and the formats' losses). */
class ContentNegotiationTest {
    private static TupleQueryResultFormat tuple(String accept) {
        return ContentNegotiation.choose(accept, Formats.TUPLE).map(ContentNegotiation.Offer::value).orElse(null);
    }

    private static RDFFormat rdf(String accept) {
        return ContentNegotiation.choose(accept, Formats.RDF).map(ContentNegotiation.Offer::value).orElse(null);
    }

    @Test
    void rdf4jsClientGetsBinaryAndWithoutItJsonRatherThanCsv() {
        // HTTPRepository 5.2: its preferred format at q=1, every other registered one at q=0.8, CSV listed first
        assertEquals(TupleQueryResultFormat.BINARY, tuple("text/csv;q=0.8, application/sparql-results+json;q=0.8, "
                + "application/x-binary-rdf-results-table"));
        assertEquals(TupleQueryResultFormat.JSON, tuple("text/csv;q=0.8, application/sparql-results+json;q=0.8, "
                + "application/sparql-results+xml;q=0.8"));
        assertEquals(TupleQueryResultFormat.TSV, tuple("text/csv;q=0.8, text/tab-separated-values;q=0.8"));
    }

    @Test
    void qualityDecidesFirst() {
        assertEquals(TupleQueryResultFormat.CSV, tuple("text/csv"));
        assertEquals(TupleQueryResultFormat.CSV, tuple("text/csv;q=1, application/sparql-results+json;q=0.5"));
        assertEquals(TupleQueryResultFormat.SPARQL, tuple("text/csv;q=0.5, application/sparql-results+xml;q=0.6"));
        assertEquals(TupleQueryResultFormat.CSV, tuple("text/html;q=0.9, text/csv;q=0.95, */*;q=0.1"));
    }

    @Test
    void aNamedTypeBeatsAWildcardOfEqualQuality() {
        assertEquals(TupleQueryResultFormat.CSV, tuple("text/csv, */*"));
        assertEquals(TupleQueryResultFormat.TSV, tuple("application/*;q=0.9, text/tab-separated-values;q=0.9"));
    }

    @Test
    void wildcardsReachLosslessFormatsFirst() {
        assertEquals(TupleQueryResultFormat.JSON, tuple("*/*"));
        assertEquals(TupleQueryResultFormat.JSON, tuple(null));
        assertEquals(TupleQueryResultFormat.TSV, tuple("text/*"), "TSV keeps datatypes, CSV does not");
        assertEquals(RDFFormat.TURTLE, rdf("*/*"));
        assertEquals(RDFFormat.TURTLE, rdf("application/rdf+xml, text/turtle"), "equal q: RDF/XML cannot write every IRI");
    }

    @Test
    void theMostSpecificRangeSetsTheQuality() {
        // text/csv excluded by its own q=0 even though */* would allow it; JSON excluded the same way
        assertEquals(TupleQueryResultFormat.SPARQL, tuple("text/csv;q=0, application/sparql-results+json;q=0, "
                + "application/json;q=0, */*;q=0.5"));
        assertEquals(Optional.empty(), ContentNegotiation.choose("image/png, text/csv;q=0", Formats.TUPLE));
    }

    @Test
    void errorsAreJsonWhenJsonIsWhatTheClientPrefers() {
        assertTrue(ContentNegotiation.prefersJson("application/sparql-results+json"));
        assertTrue(ContentNegotiation.prefersJson("application/json"));
        assertFalse(ContentNegotiation.prefersJson("application/x-binary-rdf-results-table, application/sparql-results+json;q=0.8"));
        assertFalse(ContentNegotiation.prefersJson("*/*"));
        assertFalse(ContentNegotiation.prefersJson(null));
    }
}
