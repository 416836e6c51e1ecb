"""A small deterministic Turtle writer, in the style of kb-plugin's TurtleDoc.

Subjects are written as whole blocks (``:Face1 a cad:Face ;`` then one predicate per line),
in the order they are added; numbers with 9 decimals, rounded half-even from the exact
binary value and tiny noise written as 0 (what kb-plugin's ``Num.fmt`` does, so that files
of both generators look alike and compare byte for byte run after run).
"""
from __future__ import annotations

import re

RDF = "http://www.w3.org/1999/02/22-rdf-syntax-ns#"
RDFS = "http://www.w3.org/2000/01/rdf-schema#"
OWL = "http://www.w3.org/2002/07/owl#"
XSD = "http://www.w3.org/2001/XMLSchema#"
CAD = "http://kb.local/rest/kb/cad.owl#"
GRASP = "http://kb.local/rest/kb/bd-thesis-dev.owl#"
SMEROBOTICS = "http://kb.local/rest/kb/smerobotics.owl#"
SWDL = "http://kb.local/rest/kb/swdl.owl#"

STANDARD_PREFIXES = (
    ("rdf", RDF), ("rdfs", RDFS), ("owl", OWL), ("xsd", XSD),
    ("cad", CAD), ("smerobotics", SMEROBOTICS), ("swdl", SWDL),
)

_LOCAL = re.compile(r"[A-Za-z_][A-Za-z0-9_\-]*\Z")


def num(value: float) -> str:
    """Plain decimal text, 9 decimals, always with a '.' ("50.0", "-0.5"); -0 and noise below 5e-10 are "0.0"."""
    if value != value or value in (float("inf"), float("-inf")):
        raise ValueError(f"not a finite number: {value}")
    text = "%.9f" % value
    text = text.rstrip("0")
    if text.endswith("."):
        text += "0"
    return "0.0" if text == "-0.0" else text


def double(value: float) -> str:
    return '"' + num(value) + '"^^xsd:double'


def string(text: str) -> str:
    escaped = (text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
               .replace("\r", "\\r").replace("\t", "\\t"))
    return '"' + escaped + '"'


def boolean(value: bool) -> str:
    return "true" if value else "false"


class TurtleWriter:
    """Collects comment lines, prefixes and subject blocks; ``render()`` joins them (UTF-8)."""

    media_type = "text/turtle"

    def __init__(self, namespace: str):
        self.namespace = namespace
        self.comments: list[str] = []
        self.prefixes = list(STANDARD_PREFIXES) + [("", namespace)]
        self._chunks: list[str] = []

    def comment(self, line: str) -> None:
        self.comments.append(line.replace("\n", " "))

    def iri(self, full: str) -> str:
        """The shortest prefixed form of a full IRI, else <full>."""
        best = None
        for prefix, ns in self.prefixes:
            if full.startswith(ns) and _LOCAL.match(full[len(ns):]) and (best is None or len(ns) > len(best[1])):
                best = (prefix, ns)
        return f"{best[0]}:{full[len(best[1]):]}" if best else f"<{full}>"

    def local(self, name: str) -> str:
        """A term in the file's own namespace (local names are minted to be valid prefixed names)."""
        return ":" + name

    def block(self, subject: str, type_term: str, pairs: list[tuple[str, str]]) -> None:
        """One subject: ``subject a type ; p1 o1 ; …`` — subject and terms already in Turtle form."""
        lines = [f"\n{subject} a {type_term}"]
        for predicate, obj in pairs:
            lines.append(f" ;\n    {predicate} {obj}")
        lines.append(" .\n")
        self._chunks.append("".join(lines))

    def line(self, subject: str, type_term: str, pairs) -> None:
        """A small subject on one line (points, directions, triangles: most of a part's subjects)."""
        self._chunks.append(f"{subject} a {type_term}" + "".join(f" ; {p} {o}" for p, o in pairs) + " .\n")

    # the writer's hot path: most of a part's statements are its mesh's points and triangles
    def point(self, term: str, x: str, y: str, z: str) -> None:
        self._chunks.append(f"{term} a cad:Point ; cad:x {x} ; cad:y {y} ; cad:z {z} .\n")

    def triangles(self, terms: list[str], nodes: list[tuple[str, str, str]]) -> None:
        self._chunks.append("".join(f"{t} a cad:Triangle ; cad:firstNode {a} ; cad:secondNode {b} ; cad:thirdNode {c} .\n"
                                    for t, (a, b, c) in zip(terms, nodes)))

    def render(self) -> bytes:
        head = [f"# {c}\n" for c in self.comments]
        head += [f"@prefix {p}: <{ns}> .\n" for p, ns in self.prefixes]
        return ("".join(head) + "".join(self._chunks)).encode("utf-8")
