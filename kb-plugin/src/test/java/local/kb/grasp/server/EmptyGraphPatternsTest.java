package local.kb.grasp.server;

import org.eclipse.rdf4j.model.Resource;
import org.eclipse.rdf4j.model.impl.SimpleValueFactory;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

/** The text rewrite of {@code GRAPH ?g {}}, expected texts written by hand. */
class EmptyGraphPatternsTest {
    private static final List<Resource> GRAPHS = List.of(
            SimpleValueFactory.getInstance().createIRI("http://g.example/1"), SimpleValueFactory.getInstance().createIRI("http://g.example/2"));

    @Test
    void aVariableRangesOverTheGraphs() {
        assertEquals("SELECT ?g WHERE { VALUES ?g { <http://g.example/1> <http://g.example/2> } }",
                EmptyGraphPatterns.rewrite("SELECT ?g WHERE { GRAPH ?g {} }", () -> GRAPHS));
        assertEquals("SELECT * { ?s ?p ?o . VALUES $g { <http://g.example/1> <http://g.example/2> } }",
                EmptyGraphPatterns.rewrite("SELECT * { ?s ?p ?o . Graph $g { #\n } }", () -> GRAPHS));
    }

    @Test
    void aNamedGraphIsTestedForStatements() {
        assertEquals("ASK { FILTER EXISTS { GRAPH ex:g { ?kb_empty_graph_s ?kb_empty_graph_p ?kb_empty_graph_o } } }",
                EmptyGraphPatterns.rewrite("ASK { GRAPH ex:g {} }", () -> GRAPHS));
        assertEquals("ASK { FILTER EXISTS { GRAPH <http://x/> { ?kb_empty_graph_s ?kb_empty_graph_p ?kb_empty_graph_o } } }",
                EmptyGraphPatterns.rewrite("ASK { GRAPH <http://x/> {} }", () -> GRAPHS));
    }

    @Test
    void strings_iris_comments_and_other_patterns_stay() {
        AtomicInteger asked = new AtomicInteger();
        for (String q : List.of(
                "SELECT ?x { BIND(\"GRAPH ?g {}\" AS ?x) }",
                "SELECT ?x { BIND('''a\nGRAPH ?g {}''' AS ?x) }",
                "SELECT ?x { # GRAPH ?g {}\n ?x ?p ?o }",
                "SELECT ?x { ?x <http://e/GRAPH> ?o . ?x ?p <urn:GRAPH:x> }",
                "SELECT ?x { GRAPH ?g { ?x ?p ?o } }",
                "SELECT ?graph { ?graph ?p ?o }",
                "SELECT ?x { ?x ex:graph ?o }")) {
            assertSame(q, EmptyGraphPatterns.rewrite(q, () -> {
                asked.incrementAndGet();
                return GRAPHS;
            }), q);
        }
        assertEquals(0, asked.get(), "the graphs are asked for only when a pattern needs them");
    }
}
