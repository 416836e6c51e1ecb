"""One solid as OntoBREP (docs/design.md): Compound → Solid → Shell → Face → Wire → Edge → Vertex,
surfaces, curves, points and a triangulation per face.

Topology comes from OpenCascade's indexed maps (``TopExp.MapShapes_s``), which hold each
sub-shape once whatever its orientation, so an edge shared by two faces and a vertex shared
by three edges are one individual each. Local names are ``<Kind><n>`` numbered across the
whole file (several parts share the file's namespace); points and directions are shared
within a part where their written coordinates are equal, never across parts, so that
deleting one part (sparql/parts/delete.ru) leaves the others whole.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable

from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepBndLib import BRepBndLib
from OCP.BRepGProp import BRepGProp
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.BRepTools import BRepTools, BRepTools_WireExplorer
from OCP.Bnd import Bnd_Box
from OCP.GProp import GProp_GProps
from OCP.IMeshTools import IMeshTools_MeshAlgoType, IMeshTools_Parameters
from OCP.TopAbs import TopAbs_Orientation, TopAbs_ShapeEnum
from OCP.TopExp import TopExp, TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Shape
from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as ShapeMap

from . import curves, surfaces
from .turtle import TurtleWriter, double, boolean

S = TopAbs_ShapeEnum
CONTAINS_PER_LINE = 8
# BRepMesh runs on at least this many faces at a time and at most this many times per part:
# enough steps for a progress bar, few enough calls that the batches cost nothing measurable
MESH_BATCH_FACES = 50
MESH_BATCHES = 50


class Counters:
    """Running numbers per kind of local name (Face1, Face2, …) across one file."""

    def __init__(self):
        self._n: dict[str, int] = {}

    def next(self, kind: str) -> str:
        n = self._n.get(kind, 0) + 1
        self._n[kind] = n
        return f"{kind}{n}"

    def reserve(self, kind: str, count: int) -> int:
        """Takes ``count`` numbers at once (a face's triangles); returns the first."""
        first = self._n.get(kind, 0) + 1
        self._n[kind] = first + count - 1
        return first


@dataclass
class PartStats:
    """What was written for one part (the tests and the command line report it)."""
    faces: int = 0
    by_surface: dict[str, int] = field(default_factory=dict)
    recognised: int = 0        # free-form faces written as analytic surfaces
    recognised_as: dict[str, int] = field(default_factory=dict)  # of them, how many per analytic kind written
    recognised_from: dict[str, int] = field(default_factory=dict)  # … and per kind the file wrote (BSplineSurface, …)
    merged_faces: int = 0      # faces of the file joined into others on the same surface (step_import.merging)
    triangles: int = 0
    untriangulated: list[str] = field(default_factory=list)
    remeshed: list[str] = field(default_factory=list)  # faces the first meshing left empty, meshed again
    open_edges: int = 0        # mesh edges of a closed solid that only one triangle has (0: the mesh is closed)
    mesh_seconds: float = 0.0  # BRepMesh's share of writing the part


def mesh_parameters(linear: float, angular: float, parallel: bool) -> IMeshTools_Parameters:
    """BRepMesh's settings: absolute linear deflection (mm), angular deflection, and the Delabella
    triangulator, which meshes a planar face with many holes several times faster than the default
    Watson algorithm (0.13 s instead of 1.0 s for a plate with 24 holes), with the same nodes."""
    p = IMeshTools_Parameters()
    p.Deflection = linear
    p.Angle = angular
    p.InParallel = parallel
    p.MeshAlgo = IMeshTools_MeshAlgoType.IMeshTools_MeshAlgoType_Delabella
    return p


def retry_parameters(linear: float, angular: float, parallel: bool) -> list[IMeshTools_Parameters]:
    """What BRepMesh is asked again for a face it left without triangles, in this order: the face
    alone with Watson's triangulator (the default one, where Delabella can fail), then without the
    check of the surface's deflection between the nodes, then twice the angle and four times the
    linear deflection. Never finer: a finer deflection would cut the face's edges again, which its
    neighbours' triangles already share, and open the mesh along them."""
    watson = mesh_parameters(linear, angular, parallel)
    watson.MeshAlgo = IMeshTools_MeshAlgoType.IMeshTools_MeshAlgoType_Watson
    unchecked = mesh_parameters(linear, angular, parallel)
    unchecked.MeshAlgo = IMeshTools_MeshAlgoType.IMeshTools_MeshAlgoType_Watson
    unchecked.ControlSurfaceDeflection = False
    coarser = mesh_parameters(4 * linear, 2 * angular, parallel)
    coarser.MeshAlgo = IMeshTools_MeshAlgoType.IMeshTools_MeshAlgoType_Watson
    return [watson, unchecked, coarser]


def has_triangles(face) -> bool:
    mesh = BRep_Tool.Triangulation_s(face, TopLoc_Location())
    return mesh is not None and mesh.NbTriangles() > 0


def shape_map(shape: TopoDS_Shape, kind) -> ShapeMap:
    m = ShapeMap()
    TopExp.MapShapes_s(shape, kind, m)
    return m


def size_of(shape: TopoDS_Shape) -> float:
    """The diagonal of the shape's bounding box (mm): the scale of the part's mesh deflection."""
    box = Bnd_Box()
    BRepBndLib.Add_s(shape, box, False)
    if box.IsVoid():
        return 0.0
    a, b = box.CornerMin(), box.CornerMax()
    return ((b.X() - a.X()) ** 2 + (b.Y() - a.Y()) ** 2 + (b.Z() - a.Z()) ** 2) ** 0.5


def is_inside_out(solid: TopoDS_Shape) -> bool:
    """True when the solid's faces are oriented so that their normals point into the material
    (a negative volume): then every outward normal and winding is the other way round."""
    props = GProp_GProps()
    BRepGProp.VolumeProperties_s(solid, props)
    return props.Mass() < 0


class PartWriter:
    def __init__(self, out: TurtleWriter, counters: Counters, linear_deflection: float,
                 angular_deflection: float, parallel: bool):
        self.out = out
        self.counters = counters
        self.linear = linear_deflection
        self.angular = angular_deflection
        self.parallel = parallel
        self._remeshed: list[int] = []  # indices (in the solid's face map) of the faces meshed again
        self._edge_uses: dict[tuple[str, str], int] = {}
        self.points: dict[tuple[str, str, str], str] = {}
        self.directions: dict[tuple[str, str, str], str] = {}
        self.numbers: dict[float, str] = {}  # coordinates repeat a lot (a plane's nodes share one)
        self.stats = PartStats()

    # ------------------------------------------------------------------ geometry nodes
    def double(self, v: float) -> str:
        text = self.numbers.get(v)
        if text is None:
            text = self.numbers[v] = double(v)
        return text

    def point(self, p) -> str:
        xyz = (self.double(p[0]), self.double(p[1]), self.double(p[2]))
        term = self.points.get(xyz)
        if term is None:
            term = self.out.local(self.counters.next("Point"))
            self.points[xyz] = term
            self.out.point(term, *xyz)
        return term

    def direction(self, d) -> str:
        xyz = (double(d[0]), double(d[1]), double(d[2]))
        term = self.directions.get(xyz)
        if term is None:
            term = self.out.local(self.counters.next("Direction"))
            self.directions[xyz] = term
            self.out.line(term, "cad:Direction", (("cad:x", xyz[0]), ("cad:y", xyz[1]), ("cad:z", xyz[2])))
        return term

    # ------------------------------------------------------------------ the part
    def mesh(self, solid: TopoDS_Shape, on_faces: Callable[[int], None] = lambda done: None) -> None:
        """Triangulates the solid's faces with BRepMesh, in batches of faces so that ``on_faces``
        can tell how many are done. BRepMesh meshes an edge that an earlier batch meshed with the
        nodes it has, so the triangles are those of meshing the solid at once; the batches depend
        on the face count only, so the same file still gives the same document."""
        BRepTools.Clean_s(solid)  # a mesh carried by the file would not follow our deflection
        started = time.perf_counter()
        parameters = mesh_parameters(self.linear, self.angular, self.parallel)
        faces = shape_map(solid, S.TopAbs_FACE)
        n = faces.Size()
        batch = max(MESH_BATCH_FACES, -(-n // MESH_BATCHES))
        for first in range(1, n + 1, batch):
            last = min(n, first + batch - 1)
            BRepMesh_IncrementalMesh(_compound_of(faces, first, last), parameters)
            on_faces(last)
        self.mesh_faces_left_empty(faces)
        self.stats.mesh_seconds = time.perf_counter() - started

    def mesh_faces_left_empty(self, faces: ShapeMap) -> None:
        """Meshes again, one at a time, the faces BRepMesh left without triangles (retry_parameters);
        what stays empty is written without triangles and named in the warnings."""
        for i in range(1, faces.Size() + 1):
            face = TopoDS.Face(faces.FindKey(i))
            if has_triangles(face):
                continue
            for parameters in retry_parameters(self.linear, self.angular, self.parallel):
                BRepMesh_IncrementalMesh(face, parameters)
                if has_triangles(face):
                    self._remeshed.append(i)
                    break

    def write(self, solid: TopoDS_Shape, closed: bool, compound: str,
              on_faces: Callable[[int], None] = lambda done: None) -> None:
        """Writes the solid (an OpenCascade solid, or a stand-in holding an open shell when
        ``closed`` is False), meshed by ``mesh``, as the compound ``compound``; ``on_faces``
        hears how many of its faces are written."""
        flipped = closed and is_inside_out(solid)
        shells = shape_map(solid, S.TopAbs_SHELL)
        faces = shape_map(solid, S.TopAbs_FACE)
        wires = shape_map(solid, S.TopAbs_WIRE)
        edges = shape_map(solid, S.TopAbs_EDGE)
        vertices = shape_map(solid, S.TopAbs_VERTEX)
        c = self.counters
        sol = self.out.local(c.next("Solid"))
        shell_terms = [self.out.local(c.next("Shell")) for _ in range(shells.Size())]
        face_terms = [self.out.local(c.next("Face")) for _ in range(faces.Size())]
        wire_terms = [self.out.local(c.next("Wire")) for _ in range(wires.Size())]
        edge_terms: list[str | None] = [self.out.local(c.next("Edge")) for _ in range(edges.Size())]
        vertex_terms = [self.out.local(c.next("Vertex")) for _ in range(vertices.Size())]

        self.out.block(compound, "cad:Compound", [("cad:contains", sol)])
        self.out.block(sol, "cad:Solid", [("cad:boundedBy", ", ".join(shell_terms))])
        for i in range(1, shells.Size() + 1):
            members = [face_terms[faces.FindIndex(f) - 1] for f in _explore(shells.FindKey(i), S.TopAbs_FACE)]
            self.out.block(shell_terms[i - 1], "cad:Shell", self._listed("cad:contains", _unique(members)))

        degenerate = set()
        for i in range(1, edges.Size() + 1):
            if BRep_Tool.Degenerated_s(TopoDS.Edge(edges.FindKey(i))):
                degenerate.add(i)  # a pole or apex of the surface: no curve in space, no edge in OntoBREP
                edge_terms[i - 1] = None

        self._edge_uses: dict[tuple[str, str], int] = {}
        for i in range(1, faces.Size() + 1):
            self._face(TopoDS.Face(faces.FindKey(i)), face_terms[i - 1], flipped, wires, wire_terms, edges, edge_terms)
            on_faces(i)
        self.stats.remeshed = [face_terms[i - 1][1:] for i in self._remeshed]
        # a closed solid's mesh is closed when each triangle side is a side of exactly one other
        # triangle (the faces' triangles share the nodes of their edges, points by coordinates)
        if closed:
            self.stats.open_edges = sum(1 for uses in self._edge_uses.values() if uses == 1)
        for i in range(1, edges.Size() + 1):
            if i not in degenerate:
                self._edge(TopoDS.Edge(edges.FindKey(i)), edge_terms[i - 1], vertices, vertex_terms)
        for i in range(1, vertices.Size() + 1):
            p = BRep_Tool.Pnt_s(TopoDS.Vertex(vertices.FindKey(i)))
            self.out.block(vertex_terms[i - 1], "cad:Vertex", [("cad:representedBy", self.point((p.X(), p.Y(), p.Z())))])

    def _listed(self, predicate: str, terms: list[str]) -> list[tuple[str, str]]:
        """A long object list, CONTAINS_PER_LINE objects per line."""
        rows = [terms[k:k + CONTAINS_PER_LINE] for k in range(0, len(terms), CONTAINS_PER_LINE)]
        return [(predicate, ", ".join(row)) for row in rows]

    # ------------------------------------------------------------------ faces
    def _face(self, face, term, flipped, wires, wire_terms, edges, edge_terms) -> None:
        fs = surfaces.analyse(face, flipped)
        info = fs.surface
        self.stats.faces += 1
        self.stats.by_surface[info.kind] = self.stats.by_surface.get(info.kind, 0) + 1
        if info.recognised_from:
            self.stats.recognised += 1
            self.stats.recognised_as[info.kind] = self.stats.recognised_as.get(info.kind, 0) + 1
            self.stats.recognised_from[info.recognised_from] = self.stats.recognised_from.get(info.recognised_from, 0) + 1
        surface = self.out.local(self.counters.next(info.kind))

        outer = BRepTools.OuterWire_s(face)
        face_wires = _unique([wires.FindIndex(w) for w in _explore(face, S.TopAbs_WIRE)])
        if not outer.IsNull() and wires.FindIndex(outer) in face_wires:
            face_wires.remove(wires.FindIndex(outer))
            face_wires.insert(0, wires.FindIndex(outer))
        pairs = [("cad:boundedBy", ", ".join(wire_terms[w - 1] for w in face_wires))] if face_wires else []
        if not outer.IsNull():
            pairs.append(("cad:outerWire", wire_terms[wires.FindIndex(outer) - 1]))
        pairs.append(("cad:representedBy", surface))
        triangles = self._triangles(face, flipped)
        uses = self._edge_uses
        for a, b, c in triangles:
            for p, q in ((a, b), (b, c), (c, a)):
                if p != q:  # a side of no length (two nodes of a pole at one point) joins nothing
                    side = (p, q) if p < q else (q, p)
                    uses[side] = uses.get(side, 0) + 1
        triangulation = None
        if triangles:
            triangulation = self.out.local(self.counters.next("Triangulation"))
            pairs.append(("cad:triangulatedBy", triangulation))
        else:
            self.stats.untriangulated.append(term[1:])
        pairs.append(("cad:hasForwardOrientation", boolean(fs.forward)))
        self.out.block(term, "cad:Face", pairs)
        self._surface(surface, info)
        for w in face_wires:
            self._wire(TopoDS.Wire(wires.FindKey(w)), face, wire_terms[w - 1], edges, edge_terms)
        if triangulation:
            first = self.counters.reserve("Triangle", len(triangles))
            triangle_terms = [f":Triangle{first + k}" for k in range(len(triangles))]
            self.out.block(triangulation, "cad:Triangulation", self._listed("cad:contains", triangle_terms))
            self.out.triangles(triangle_terms, triangles)
            self.stats.triangles += len(triangles)

    def _surface(self, term: str, info) -> None:
        if info.kind == "FreeformSurface":
            self.out.block(term, "cad:FreeformSurface", [("cad:surfaceKind", f'"{info.freeform_kind}"')])
            return
        pairs = [("cad:position", self.point(info.position))]
        if info.kind == "Plane":
            pairs.append(("cad:directionNormal", self.direction(info.z)))
        pairs += [("cad:directionX", self.direction(info.x)), ("cad:directionY", self.direction(info.y)),
                  ("cad:directionZ", self.direction(info.z))]
        pairs += [(f"cad:{k}", double(v)) for k, v in info.numbers.items()]
        self.out.block(term, f"cad:{info.kind}", pairs)

    def _wire(self, wire, face, term, edges, edge_terms) -> None:
        ordered = []
        explorer = BRepTools_WireExplorer(wire, face)
        while explorer.More():
            ordered.append(edges.FindIndex(explorer.Current()))
            explorer.Next()
        # the wire explorer skips what it cannot chain (e.g. a broken loop): take those in explorer order
        for e in _explore(wire, S.TopAbs_EDGE):
            ordered.append(edges.FindIndex(e))
        members = [edge_terms[i - 1] for i in _unique(ordered) if edge_terms[i - 1] is not None]
        pairs = [("cad:firstElement", members[0])] if members else []
        self.out.block(term, "cad:Wire", pairs + self._listed("cad:contains", members))

    def _triangles(self, face, flipped) -> list[tuple[str, str, str]]:
        location = TopLoc_Location()
        mesh = BRep_Tool.Triangulation_s(face, location)
        if mesh is None or mesh.NbTriangles() == 0:
            return []
        trsf = None if location.IsIdentity() else location.Transformation()
        nodes = []
        point, node = self.point, mesh.Node
        for i in range(1, mesh.NbNodes() + 1):
            p = node(i)
            if trsf is not None:
                p = p.Transformed(trsf)
            nodes.append(point((p.X(), p.Y(), p.Z())))
        # OpenCascade winds triangles along the surface's parametric normal: reverse them where
        # the face's outward normal is the other way (a reversed face, or an inside-out solid)
        reverse = (face.Orientation() == TopAbs_Orientation.TopAbs_REVERSED) != flipped
        result = []
        triangle = mesh.Triangle
        for i in range(1, mesh.NbTriangles() + 1):
            a, b, c = triangle(i).Get()
            if a == b or b == c or a == c:
                continue
            result.append((nodes[a - 1], nodes[c - 1], nodes[b - 1]) if reverse else (nodes[a - 1], nodes[b - 1], nodes[c - 1]))
        return result

    # ------------------------------------------------------------------ edges
    def _edge(self, edge, term, vertices, vertex_terms) -> None:
        info = curves.curve_of(edge, self.linear, self.angular)
        curve = self.out.local(self.counters.next(info.kind))
        first, last = TopExp.FirstVertex_s(edge), TopExp.LastVertex_s(edge)
        bounds = []
        for v in (first, last):
            if not v.IsNull():
                t = vertex_terms[vertices.FindIndex(v) - 1]
                if t not in bounds:
                    bounds.append(t)  # a closed edge (a full circle) is bounded by its one vertex
        pairs = [("cad:boundedBy", ", ".join(bounds))] if bounds else []
        pairs.append(("cad:representedBy", curve))
        self.out.block(term, "cad:Edge", pairs)
        if info.kind == "Line":
            self.out.block(curve, "cad:Line", [("cad:position", self.point(info.position)),
                                                ("cad:direction", self.direction(info.direction))])
            return
        if info.kind == "FreeformCurve":
            self.out.block(curve, "cad:FreeformCurve", [("cad:polyline", _polyline(info.polyline))])
            return
        pairs = [("cad:position", self.point(info.position)), ("cad:directionX", self.direction(info.x)),
                 ("cad:directionY", self.direction(info.y)), ("cad:directionZ", self.direction(info.z))]
        pairs += [(f"cad:{k}", double(v)) for k, v in info.numbers.items()]
        if info.polyline:
            pairs.append(("cad:polyline", _polyline(info.polyline)))
        self.out.block(curve, f"cad:{info.kind}", pairs)


def _polyline(points) -> str:
    from .turtle import num
    return '"' + " ".join(f"{num(p[0])} {num(p[1])} {num(p[2])}" for p in points) + '"'


def _compound_of(faces: ShapeMap, first: int, last: int) -> TopoDS_Compound:
    """The faces ``first`` to ``last`` (1-based, inclusive) of an indexed map, as one shape."""
    builder = BRep_Builder()
    compound = TopoDS_Compound()
    builder.MakeCompound(compound)
    for i in range(first, last + 1):
        builder.Add(compound, faces.FindKey(i))
    return compound


def _explore(shape: TopoDS_Shape, kind):
    explorer = TopExp_Explorer(shape, kind)
    while explorer.More():
        yield explorer.Current()
        explorer.Next()


def _unique(items: list) -> list:
    seen = set()
    out = []
    for item in items:
        if item not in seen:
            seen.add(item)
            out.append(item)
    return out
