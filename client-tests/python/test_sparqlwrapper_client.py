"""SPARQLWrapper 2.0 against the server: result formats, addDefaultGraph / addNamedGraph, updates."""
import urllib.parse

import pytest
from SPARQLWrapper import JSON, POST, TSV, XML, SPARQLWrapper
from SPARQLWrapper.SPARQLExceptions import QueryBadFormed

from conftest import http
from terms import TERMS, TERMS_GRAPH, expected_objects

XSD = "http://www.w3.org/2001/XMLSchema#"


@pytest.fixture(scope="module")
def loaded(repo):
    status, _, body = http("POST", repo + "/statements?context=" + urllib.parse.quote("<%s>" % TERMS_GRAPH),
                           TERMS, {"Content-Type": "application/n-triples"})
    assert status == 204, body
    status, _, body = http("POST", repo + "/statements", """
        INSERT DATA {
          GRAPH <http://w.example/g1> { <http://w.example/s> <http://w.example/p> "one" }
          GRAPH <http://w.example/g2> { <http://w.example/s> <http://w.example/p> "two" }
        }""", {"Content-Type": "application/sparql-update"})
    assert status == 204, body
    return repo


def json_term(b):
    """A SPARQL JSON binding as terms.term() gives a term: (kind, value, datatype, language)."""
    if b["type"] == "uri":
        return ("URIRef", b["value"], None, None)
    if b["type"] == "bnode":
        return ("BNode", b["value"], None, None)
    return ("literal", b["value"], b.get("datatype"), b.get("xml:lang"))


def test_json_results_carry_every_term_as_stored(loaded):
    sparql = SPARQLWrapper(loaded)
    sparql.setQuery("SELECT ?p ?o WHERE { GRAPH <%s> { <http://t.example/s> ?p ?o } }" % TERMS_GRAPH)
    sparql.setReturnFormat(JSON)
    rows = sparql.queryAndConvert()["results"]["bindings"]
    assert {r["p"]["value"]: json_term(r["o"]) for r in rows} == expected_objects()


def test_xml_and_tsv_results_keep_lexical_forms(loaded):
    sparql = SPARQLWrapper(loaded)
    sparql.setQuery("SELECT ?o WHERE { GRAPH <%s> { <http://t.example/s> <http://t.example/int>|<http://t.example/double> ?o } }"
                    % TERMS_GRAPH)
    sparql.setReturnFormat(XML)
    doc = sparql.queryAndConvert()
    literals = {(e.firstChild.data, e.getAttribute("datatype")) for e in doc.getElementsByTagName("literal")}
    assert literals == {("007", XSD + "int"), ("0.0", XSD + "double")}

    sparql.setReturnFormat(TSV)
    tsv = sparql.queryAndConvert().decode("utf-8").splitlines()
    assert tsv[0] == "?o"
    assert set(tsv[1:]) == {'"007"^^<%sint>' % XSD, '"0.0"^^<%sdouble>' % XSD}


def test_add_default_graph_and_add_named_graph_select_the_dataset(loaded):
    sparql = SPARQLWrapper(loaded)
    sparql.setReturnFormat(JSON)
    sparql.setQuery("SELECT ?o WHERE { <http://w.example/s> <http://w.example/p> ?o }")
    sparql.addDefaultGraph("http://w.example/g1")
    assert [r["o"]["value"] for r in sparql.queryAndConvert()["results"]["bindings"]] == ["one"]

    named = SPARQLWrapper(loaded)
    named.setReturnFormat(JSON)
    named.setQuery("SELECT ?g ?o WHERE { GRAPH ?g { <http://w.example/s> <http://w.example/p> ?o } }")
    named.addNamedGraph("http://w.example/g2")
    rows = named.queryAndConvert()["results"]["bindings"]
    assert [(r["g"]["value"], r["o"]["value"]) for r in rows] == [("http://w.example/g2", "two")]


def test_updates_and_a_refused_parameter(loaded):
    update = SPARQLWrapper(loaded, updateEndpoint=loaded + "/statements")
    update.setMethod(POST)
    update.setQuery('INSERT DATA { <http://w.example/new> <http://w.example/p> "x"@en }')
    update.query()
    ask = SPARQLWrapper(loaded)
    ask.setReturnFormat(JSON)
    ask.setQuery('ASK { <http://w.example/new> <http://w.example/p> "x"@en }')
    assert ask.queryAndConvert()["boolean"] is True

    # default-graph-uri belongs to queries: sent with an update it is refused, not ignored
    wrong = SPARQLWrapper(loaded, updateEndpoint=loaded + "/statements")
    wrong.setMethod(POST)
    wrong.addParameter("default-graph-uri", "http://w.example/g1")
    wrong.setQuery('INSERT DATA { <http://w.example/never> <http://w.example/p> 1 }')
    with pytest.raises(QueryBadFormed):
        wrong.query()
    ask.setQuery("ASK { <http://w.example/never> ?p ?o }")
    assert ask.queryAndConvert()["boolean"] is False
