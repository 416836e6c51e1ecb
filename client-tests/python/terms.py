"""Data the client tests upload, and what they expect back: terms that a lossy format or a normalising
writer changes (language tag, a string that looks like an IRI, lexical forms of numbers and booleans)."""
import rdflib

# rdflib normalises lexical forms while parsing ("007"^^xsd:int becomes "7"): off, so that the tests see
# exactly what the server sent
rdflib.NORMALIZE_LITERALS = False

TERMS = """\
<http://t.example/s> <http://t.example/lang> "Griff"@de .
<http://t.example/s> <http://t.example/iriLikeString> "http://example.org/not-an-iri" .
<http://t.example/s> <http://t.example/iri> <http://example.org/an-iri> .
<http://t.example/s> <http://t.example/bool> "true"^^<http://www.w3.org/2001/XMLSchema#boolean> .
<http://t.example/s> <http://t.example/boolOne> "1"^^<http://www.w3.org/2001/XMLSchema#boolean> .
<http://t.example/s> <http://t.example/int> "007"^^<http://www.w3.org/2001/XMLSchema#int> .
<http://t.example/s> <http://t.example/double> "0.0"^^<http://www.w3.org/2001/XMLSchema#double> .
<http://t.example/s> <http://t.example/plusInteger> "+5"^^<http://www.w3.org/2001/XMLSchema#integer> .
<http://t.example/s> <http://t.example/decimal> "1.50"^^<http://www.w3.org/2001/XMLSchema#decimal> .
<http://t.example/s> <http://t.example/escapes> "tab\\tquote\\"line\\nend" .
<http://t.example/s> <http://t.example/dateTime> "2020-01-01T00:00:00Z"^^<http://www.w3.org/2001/XMLSchema#dateTime> .
<http://t.example/s> <http://t.example/custom> "x"^^<http://t.example/datatype> .
"""
TERMS_GRAPH = "http://t.example/graph"


def expected_graph():
    return rdflib.Graph().parse(data=TERMS, format="nt")


def term(t):
    """A term as a comparable tuple: kind, lexical form / IRI, datatype, language (rdflib's == on literals
    may compare values; the tests want the terms)."""
    if isinstance(t, rdflib.Literal):
        return ("literal", str(t), str(t.datatype) if t.datatype else None, t.language)
    return (type(t).__name__, str(t), None, None)


def expected_objects():
    return {str(p): term(o) for _, p, o in expected_graph()}
