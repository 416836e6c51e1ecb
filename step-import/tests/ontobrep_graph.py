"""Reading the importer's Turtle back with rdflib (an independent Turtle parser) and the
OntoBREP contract of docs/design.md: faces of an object, their surfaces, outward normals and
triangles. Written for the tests from docs/design.md, not from the importer's code."""
from __future__ import annotations

import math

import rdflib
from rdflib import RDF, Literal, URIRef

CAD = rdflib.Namespace("http://kb.local/rest/kb/cad.owl#")
SMEROBOTICS = rdflib.Namespace("http://kb.local/rest/kb/smerobotics.owl#")
SWDL = rdflib.Namespace("http://kb.local/rest/kb/swdl.owl#")


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return (a[0] / n, a[1] / n, a[2] / n)


class OntoBrep:
    def __init__(self, turtle: str):
        self.g = rdflib.Graph()
        self.g.parse(data=turtle, format="turtle")

    def one(self, s, p):
        values = list(self.g.objects(s, p))
        assert len(values) == 1, f"{s} {p}: {values}"
        return values[0]

    def all(self, s, p):
        return list(self.g.objects(s, p))

    def type_of(self, s):
        return self.one(s, RDF.type)

    def parts(self):
        return sorted(self.g.subjects(RDF.type, SMEROBOTICS.Part))

    def label(self, s) -> str:
        return str(self.one(s, rdflib.RDFS.label))

    def vec(self, node):
        return tuple(float(self.one(node, p)) for p in (CAD.x, CAD.y, CAD.z))

    def faces(self, part):
        faces = []
        compound = self.one(part, SMEROBOTICS.shape)
        for solid in self.all(compound, CAD.contains):
            for shell in self.all(solid, CAD.boundedBy):
                faces.extend(self.all(shell, CAD.contains))
        return sorted(faces, key=lambda f: int(str(f).rsplit("Face", 1)[1]))

    def surface(self, face):
        return self.one(face, CAD.representedBy)

    def kind(self, face) -> str:
        return str(self.type_of(self.surface(face))).rsplit("#", 1)[1]

    def forward(self, face) -> bool:
        return bool(self.one(face, CAD.hasForwardOrientation).toPython())

    def number(self, s, p) -> float:
        return float(self.one(s, p))

    def triangles(self, face):
        out = []
        for triangulation in self.all(face, CAD.triangulatedBy):
            for t in self.all(triangulation, CAD.contains):
                out.append(tuple(self.vec(self.one(t, p)) for p in (CAD.firstNode, CAD.secondNode, CAD.thirdNode)))
        return out

    def area(self, face) -> float:
        return sum(norm(cross(sub(b, a), sub(c, a))) / 2 for a, b, c in self.triangles(face))

    def outward_normal(self, face, point):
        """docs/design.md: the surface's normal (plane: directionNormal; cylinder: radially away from the
        axis; cone: away from the axis, cad.ttl), negated when cad:hasForwardOrientation is false."""
        s = self.surface(face)
        kind = self.kind(face)
        if kind == "Plane":
            n = self.vec(self.one(s, CAD.directionNormal))
        elif kind == "CylindricalSurface":
            p, axis = self.vec(self.one(s, CAD.position)), unit(self.vec(self.one(s, CAD.directionZ)))
            d = sub(point, p)
            n = sub(d, tuple(axis[i] * dot(d, axis) for i in range(3)))
        elif kind == "ConicalSurface":
            # away from the axis, perpendicular to the line from the apex through the point
            p, axis = self.vec(self.one(s, CAD.position)), unit(self.vec(self.one(s, CAD.directionZ)))
            r, semi = self.number(s, CAD.radius), self.number(s, CAD.semiAngle)
            apex = tuple(p[i] - axis[i] * r / math.tan(semi) for i in range(3))
            d = sub(point, apex)
            radial = unit(sub(d, tuple(axis[i] * dot(d, axis) for i in range(3))))
            g = unit(d)
            n = sub(radial, tuple(g[i] * dot(radial, g) for i in range(3)))
        else:
            raise ValueError(kind)
        n = unit(n)
        return n if self.forward(face) else tuple(-x for x in n)

    def wires(self, face):
        return self.all(face, CAD.boundedBy)

    def edges(self, wire):
        return self.all(wire, CAD.contains)


def triangle_normal(t):
    a, b, c = t
    return cross(sub(b, a), sub(c, a))


def centroid(t):
    return tuple((t[0][i] + t[1][i] + t[2][i]) / 3 for i in range(3))
