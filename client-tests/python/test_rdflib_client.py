"""rdflib 7.6 against the server: SPARQLStore/SPARQLUpdateStore with a graph's identifier, every result
format read by rdflib's parsers, the Graph Store's JSON-LD and the other RDF formats."""
import io
import urllib.parse

import pytest
import rdflib
from rdflib import Graph, Literal, URIRef
from rdflib.compare import isomorphic
from rdflib.plugins.stores.sparqlstore import SPARQLUpdateStore
from rdflib.query import Result

from conftest import http
from terms import TERMS, TERMS_GRAPH, expected_graph, expected_objects, term


@pytest.fixture(scope="module")
def loaded(repo):
    status, _, body = http("PUT", repo + "/rdf-graphs/service?graph=" + urllib.parse.quote(TERMS_GRAPH, safe=""),
                           TERMS, {"Content-Type": "application/n-triples"})
    assert status in (201, 204), body
    status, _, body = http("POST", repo + "/statements", """
        INSERT DATA {
          <http://d.example/s> <http://d.example/p> "default" .
          GRAPH <http://d.example/g1> { <http://d.example/s> <http://d.example/p> "one" }
          GRAPH <http://d.example/g2> { <http://d.example/s> <http://d.example/p> "two" }
        }""", {"Content-Type": "application/sparql-update"})
    assert status == 204, body
    return repo


@pytest.mark.parametrize("accept,fmt", [
    ("application/sparql-results+json", "json"),
    ("application/sparql-results+xml", "xml"),
    ("text/tab-separated-values", "tsv"),
])
def test_select_results_carry_every_term_as_stored(loaded, accept, fmt):
    query = "SELECT ?p ?o WHERE { GRAPH <%s> { <http://t.example/s> ?p ?o } }" % TERMS_GRAPH
    status, headers, body = http("GET", loaded + "?query=" + urllib.parse.quote(query), headers={"Accept": accept})
    assert status == 200, body
    assert headers["Content-Type"].startswith(accept)
    result = Result.parse(io.BytesIO(body), format=fmt)
    got = {str(row["p"]): term(row["o"]) for row in result}
    assert got == expected_objects()


@pytest.mark.parametrize("accept,fmt", [
    ("text/turtle", "turtle"),
    ("application/n-triples", "nt"),
    ("application/rdf+xml", "xml"),
    ("application/ld+json", "json-ld"),
])
def test_graph_store_get_answers_the_graphs_triples(loaded, accept, fmt):
    url = loaded + "/rdf-graphs/service?graph=" + urllib.parse.quote(TERMS_GRAPH, safe="")
    status, _, body = http("GET", url, headers={"Accept": accept})
    assert status == 200, body
    got = Graph().parse(data=body.decode("utf-8"), format=fmt)
    assert len(got) == len(expected_graph()), body.decode("utf-8")
    assert isomorphic(got, expected_graph())
    assert {term(o) for _, _, o in got} == set(expected_objects().values())


@pytest.mark.parametrize("accept,fmt", [("application/trig", "trig"), ("application/n-quads", "nquads")])
def test_graph_store_get_in_quad_formats_is_the_triples_in_the_default_graph(loaded, accept, fmt):
    url = loaded + "/rdf-graphs/service?graph=" + urllib.parse.quote(TERMS_GRAPH, safe="")
    status, _, body = http("GET", url, headers={"Accept": accept})
    assert status == 200, body
    ds = rdflib.Dataset()
    ds.parse(data=body.decode("utf-8"), format=fmt)
    assert isomorphic(ds.default_graph, expected_graph())


def test_a_graph_with_an_identifier_reads_and_writes_that_graph_only(loaded):
    store = SPARQLUpdateStore(query_endpoint=loaded, update_endpoint=loaded + "/statements")
    g1 = Graph(store, identifier=URIRef("http://d.example/g1"))
    assert {str(o) for o in g1.objects(URIRef("http://d.example/s"), URIRef("http://d.example/p"))} == {"one"}
    g1.add((URIRef("http://d.example/s"), URIRef("http://d.example/added"), Literal("0.0", datatype=rdflib.XSD.double)))
    assert term(g1.value(URIRef("http://d.example/s"), URIRef("http://d.example/added"))) == \
        ("literal", "0.0", str(rdflib.XSD.double), None)
    g2 = Graph(store, identifier=URIRef("http://d.example/g2"))
    assert g2.value(URIRef("http://d.example/s"), URIRef("http://d.example/added")) is None
    assert len(g2) == 1
    store.close()


def test_dataset_parameters_select_graphs(loaded):
    q = urllib.parse.quote("SELECT ?o WHERE { <http://d.example/s> <http://d.example/p> ?o }")

    def objects(params):
        status, _, body = http("GET", loaded + "?query=" + q + params, headers={"Accept": "application/sparql-results+json"})
        assert status == 200, body
        return {str(r["o"]) for r in Result.parse(io.BytesIO(body), format="json")}

    assert objects("") == {"default", "one", "two"}
    assert objects("&default-graph-uri=" + urllib.parse.quote("http://d.example/g2")) == {"two"}
    status, _, body = http("GET", loaded + "?query=" + q + "&default-graph-uri=relative")
    assert status == 400, body


def test_dataset_contexts_lists_every_named_graph(loaded):
    # rdflib's Dataset.contexts() asks `SELECT ?name WHERE { GRAPH ?name {} }`: one row per named graph
    # (SPARQL 1.1 §18.6). The server of these tests loads no ontologies; `loaded` made these three graphs,
    # and rdflib adds its own name for the default graph.
    store = SPARQLUpdateStore(query_endpoint=loaded, update_endpoint=loaded + "/statements")
    ds = rdflib.Dataset(store=store)
    names = {str(c.identifier) if hasattr(c, "identifier") else str(c) for c in ds.contexts()}
    assert names == {TERMS_GRAPH, "http://d.example/g1", "http://d.example/g2", str(rdflib.graph.DATASET_DEFAULT_GRAPH_ID)}
    store.close()
