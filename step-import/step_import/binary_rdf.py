"""RDF4J's binary RDF format (``application/x-binary-rdf``, version 2), for the GUI's upload.

The same statements as :class:`~step_import.turtle.TurtleWriter` writes, in the form RDF4J
reads fastest: a converted part is ~240,000 statements, which RDF4J's Turtle parser takes
~0.85 s to read and its binary parser ~0.1 s (docs/benchmarks.md, "A STEP file to annotated
and drawn"). Turtle stays the format of the command line and the endpoint's default.

The writer takes the terms in the Turtle form the OntoBREP writer builds them in
(``:Face1``, ``cad:x``, ``"1.5"^^xsd:double``, ``"a label"``, ``true``, ``<http://…>``, and
object lists ``:Face1, :Face2``), so that one writer of the part serves both formats.

The format, as RDF4J's ``BinaryRDFParser`` reads it: ``BRDF``, the version as a 32-bit
big-endian integer, the charset's name; then records, each a type byte: ``0`` namespace
(prefix, name), ``1`` statement (subject, predicate, object, context), ``2`` comment,
``3`` value declaration (id, value), ``127`` end. A value is a type byte and its strings:
``0`` none (the default graph), ``1`` IRI, ``3`` plain literal, ``5`` typed literal (label,
datatype IRI), ``6`` a declared value by id. Strings and ids: an unsigned LEB128 length or
number, then UTF-8 bytes. Every value is declared once and referred to by id.
"""
from __future__ import annotations

from .turtle import RDF, STANDARD_PREFIXES, XSD

_NAMESPACE, _STATEMENT, _COMMENT, _VALUE_DECL, _END = 0, 1, 2, 3, 127
_NONE, _IRI, _PLAIN_LITERAL, _TYPED_LITERAL, _REF = 0, 1, 3, 5, 6
_IRI_BYTE, _TYPED_LITERAL_BYTE = bytes((_IRI,)), bytes((_TYPED_LITERAL,))
_DOUBLE_SUFFIX = '"^^xsd:double'
_TURTLE_ESCAPES = {"\\\\": "\\", '\\"': '"', "\\n": "\n", "\\r": "\r", "\\t": "\t"}


def _varint(n: int) -> bytes:
    if n < 0x80:
        return bytes((n,))
    if n < 0x4000:
        return bytes((n & 0x7F | 0x80, n >> 7))
    out = bytearray()
    while n >= 0x80:
        out.append((n & 0x7F) | 0x80)
        n >>= 7
    out.append(n)
    return bytes(out)


def _string(text: str) -> bytes:
    data = text.encode("utf-8")
    return _varint(len(data)) + data


_XSD_DOUBLE = _string(XSD + "double")


def _unescape(body: str) -> str:
    """The text of a Turtle string as turtle.string() escapes it."""
    if "\\" not in body:
        return body
    out, i = [], 0
    while i < len(body):
        pair = body[i:i + 2]
        if pair in _TURTLE_ESCAPES:
            out.append(_TURTLE_ESCAPES[pair])
            i += 2
        else:
            out.append(body[i])
            i += 1
    return "".join(out)


class BinaryRdfWriter:
    """Collects records like TurtleWriter collects text; ``render()`` gives the document's bytes."""

    media_type = "application/x-binary-rdf"

    def __init__(self, namespace: str):
        self.namespace = namespace
        self.prefixes = dict(STANDARD_PREFIXES)
        self.prefixes[""] = namespace
        self._head: list[bytes] = [bytes([_NAMESPACE]) + _string(p) + _string(ns) for p, ns in self.prefixes.items()]
        self._records: list[bytes] = []
        self._refs: dict[str, bytes] = {}  # Turtle term → the bytes that refer to its declared value
        self._type = self._ref("rdf:type")
        # "a cad:Point" and "a cad:Triangle" with their statements' end (no context), then predicates
        self._a_point = self._type + self._ref("cad:Point") + b"\x00"
        self._a_triangle = self._type + self._ref("cad:Triangle") + b"\x00"
        self._x, self._y, self._z = self._ref("cad:x"), self._ref("cad:y"), self._ref("cad:z")
        self._first, self._second, self._third = (self._ref("cad:firstNode"), self._ref("cad:secondNode"),
                                                  self._ref("cad:thirdNode"))

    # -------------------------------------------------------------- TurtleWriter's interface
    def comment(self, line: str) -> None:
        self._head.append(bytes([_COMMENT]) + _string(line.replace("\n", " ")))

    def local(self, name: str) -> str:
        return ":" + name

    def block(self, subject: str, type_term: str, pairs) -> None:
        s = self._ref(subject)
        records = [s + self._type + self._ref(type_term)]
        for predicate, obj in pairs:
            p = self._ref(predicate)
            # an object list (":Face1, :Face2") is never a literal; a literal may hold ", "
            objects = [obj] if obj.startswith('"') else obj.split(", ")
            records.extend(s + p + self._ref(o) for o in objects)
        self._statements(records)

    line = block

    # the hot path (most statements): records joined from ready pieces, values looked up inline
    def point(self, term: str, x: str, y: str, z: str) -> None:
        get, declare = self._refs.get, self._declare
        s = get(term) or declare(term)
        self._records.append(b"".join((
            b"\x01", s, self._a_point, b"\x01", s, self._x, get(x) or declare(x),
            b"\x00\x01", s, self._y, get(y) or declare(y), b"\x00\x01", s, self._z, get(z) or declare(z), b"\x00")))

    def triangles(self, terms: list[str], nodes: list[tuple[str, str, str]]) -> None:
        get, declare = self._refs.get, self._declare
        a_triangle, first, second, third = self._a_triangle, self._first, self._second, self._third
        records = []
        for t, (a, b, c) in zip(terms, nodes):
            s = get(t) or declare(t)
            records += (b"\x01", s, a_triangle, b"\x01", s, first, get(a) or declare(a), b"\x00\x01", s, second,
                        get(b) or declare(b), b"\x00\x01", s, third, get(c) or declare(c), b"\x00")
        self._records.append(b"".join(records))

    def render(self) -> bytes:
        version = (2).to_bytes(4, "big")
        return b"".join([b"BRDF", version, _string("UTF-8"), *self._head, *self._records, bytes([_END])])

    # -------------------------------------------------------------- values
    def _statements(self, triples) -> None:
        # statement record: type, subject, predicate, object, then no context (the graph the client names)
        self._records.append(b"".join(bytes([_STATEMENT]) + t + b"\x00" for t in triples))

    def _ref(self, term: str) -> bytes:
        return self._refs.get(term) or self._declare(term)

    def _declare(self, term: str) -> bytes:
        """Declares the term's value (its record goes before any statement that refers to it)."""
        ident = _varint(len(self._refs))
        ref = self._refs[term] = bytes((_REF,)) + ident
        self._records.append(bytes((_VALUE_DECL,)) + ident + self._value(term))
        return ref

    def _value(self, term: str) -> bytes:
        # the two forms of nearly every value first: the file's own nodes and the coordinates
        if term[0] == ":":
            return _IRI_BYTE + _string(self.namespace + term[1:])
        if term.endswith(_DOUBLE_SUFFIX):
            return _TYPED_LITERAL_BYTE + _string(term[1:-len(_DOUBLE_SUFFIX)]) + _XSD_DOUBLE
        if term.startswith('"'):
            body, _, datatype = term[1:].rpartition('"')
            if not datatype:
                return bytes([_PLAIN_LITERAL]) + _string(_unescape(body))
            return bytes([_TYPED_LITERAL]) + _string(_unescape(body)) + _string(self._expand(datatype[2:]))
        if term in ("true", "false"):
            return bytes([_TYPED_LITERAL]) + _string(term) + _string(XSD + "boolean")
        if term == "a":
            return bytes([_IRI]) + _string(RDF + "type")
        return bytes([_IRI]) + _string(self._expand(term))

    def _expand(self, term: str) -> str:
        if term.startswith("<"):
            return term[1:-1]
        prefix, _, local = term.partition(":")
        return self.prefixes[prefix] + local
